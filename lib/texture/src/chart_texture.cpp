#include "auvnet/texture/chart_texture.h"

#include "auvnet/geometry/surface_point.h"
#include "auvnet/geometry/texture_fill.h"
#include "auvnet/geometry/uv_raster.h"
#include "auvnet/texture/error.h"

namespace auvnet::texture {

void check_texture_options(const TextureOptions& options) {
  if (options.size < 1 || options.size > kMaxTextureSize) {
    throw TextureError("the texture size must be from 1 to " + std::to_string(kMaxTextureSize) + ", not " +
                       std::to_string(options.size));
  }
  if (options.gutter < 0) throw TextureError("the gutter must not be negative");
  if (options.inpaint_reduction < 1) throw TextureError("the inpainting reduction must be at least 1");
}

ChartTexture chart_texture(const geometry::Mesh& mesh, const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV,
                           const Eigen::VectorXi& face_chart, int chart, const TextureOptions& options) {
  check_texture_options(options);
  std::vector<int> faces;
  Eigen::VectorXd outwards(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    if (face_chart[f] == chart) faces.push_back(static_cast<int>(f));
    const Eigen::Vector3d centre =
        (mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2))).transpose() / 3.0;
    outwards[f] = centre.squaredNorm();
  }
  const int size = options.size;
  const std::vector<geometry::TexelSource> sources = geometry::rasterize_uv(UV, FUV, faces, size, outwards);
  ChartTexture result{cv::Mat(size, size, CV_8UC4, cv::Scalar::all(0)), cv::Mat(size, size, CV_32S, cv::Scalar(-1))};
  cv::Mat covered(size, size, CV_8UC1, cv::Scalar::all(0));
  for (size_t i = 0; i < sources.size(); ++i) {
    const geometry::TexelSource& source = sources[i];
    if (source.face < 0) continue;
    const int row = static_cast<int>(i / size), col = static_cast<int>(i % size);
    result.rgba.at<cv::Vec4b>(row, col) = geometry::to_texel(geometry::surface_color(mesh, source.face, source.bary));
    result.face.at<int>(row, col) = source.face;
    covered.at<uchar>(row, col) = 255;
  }
  fill_uncovered(result.rgba, covered, options);
  return result;
}

void fill_uncovered(cv::Mat& rgba, const cv::Mat& covered, const TextureOptions& options) {
  // The gutter gives border texels their neighbours' exact colours; Telea fills what is left.
  const cv::Mat filled = geometry::grow_gutter(rgba, covered, cv::Mat(), options.gutter);
  if (cv::countNonZero(filled) > 0) geometry::inpaint_rgba(rgba, ~filled, options.inpaint_radius, options.inpaint_reduction);
}

}  // namespace auvnet::texture
