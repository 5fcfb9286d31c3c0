#include "auvnet/geometry/bake.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <thread>
#include <vector>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/surface_point.h"
#include "auvnet/geometry/texture_fill.h"
#include "auvnet/geometry/uv_raster.h"
#include "triangle_tree.h"

namespace auvnet::geometry {


cv::Mat bake_texture(const Mesh& original, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                     const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV, const BakeOptions& options) {
  if (!(options.reach > 0.0)) throw GeometryError("bake: the search reach must be positive");
  if (options.size <= 0) throw GeometryError("bake: the texture size must be positive");
  const TriangleTree tree(original.V, original.F);
  const int size = options.size;
  const std::vector<TexelSource> sources = rasterize_uv(UV, FUV, all_faces(F.rows()), size);
  std::vector<int> texels;
  for (size_t i = 0; i < sources.size(); ++i) {
    if (sources[i].face >= 0) texels.push_back(static_cast<int>(i));
  }
  // Face normals aim the search; area-weighted vertex normals, interpolated, are how a renderer
  // shades the new surface, so the detail term compares the original's normals with those.
  std::vector<Eigen::Vector3d> normal(static_cast<size_t>(F.rows()));
  Eigen::MatrixXd vertex_normal = Eigen::MatrixXd::Zero(V.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3d area_normal = (b - a).cross(c - a);
    normal[f] = area_normal.normalized();
    for (int k = 0; k < 3; ++k) vertex_normal.row(F(f, k)) += area_normal.transpose();
  }

  cv::Mat texture(size, size, CV_8UC4, cv::Scalar::all(0));
  cv::Mat found(size, size, CV_8UC1, cv::Scalar::all(0));
  auto bake_range = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const int texel = texels[i];
      const TexelSource& source = sources[static_cast<size_t>(texel)];
      const Eigen::Vector3d n = normal[source.face];
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) p += source.bary[k] * V.row(F(source.face, k)).transpose();
      std::optional<TriangleTree::Hit> hit;
      if (n.allFinite()) hit = tree.nearest_along(p, n, options.reach);
      if (!hit) {
        const TriangleTree::Hit nearest = tree.closest(p);
        if (nearest.distance <= options.reach) hit = nearest;
      }
      if (!hit) continue;
      const Eigen::Vector3d bary = barycentric(original, hit->face, hit->point);
      Eigen::Vector4f color = surface_color(original, hit->face, bary);
      Eigen::Vector3d n_smooth = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) n_smooth += source.bary[k] * vertex_normal.row(F(source.face, k)).transpose();
      n_smooth.normalize();
      if (options.detail_strength > 0.0 && n_smooth.allFinite()) {
        // |cos|: a thin sheet is wrapped from both sides, each side facing one of its normals.
        const Eigen::Vector3d n_original = surface_normal(original, hit->face, bary, face_normal(original, hit->face));
        const double shade = 1.0 - options.detail_strength * (1.0 - std::abs(n_original.dot(n_smooth)));
        color.head<3>() *= static_cast<float>(std::clamp(shade, 0.0, 1.0));
      }
      texture.at<cv::Vec4b>(texel / size, texel % size) = to_texel(color);
      found.at<uchar>(texel / size, texel % size) = 255;
    }
  };
  const size_t threads = std::max<size_t>(1, options.threads > 0 ? static_cast<size_t>(options.threads)
                                                                  : std::thread::hardware_concurrency());
  // Interleaved blocks, so that threads get similar mixes of easy and hard texels.
  const size_t block = 4096;
  std::vector<std::thread> workers;
  for (size_t t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      for (size_t begin = t * block; begin < texels.size(); begin += threads * block) {
        bake_range(begin, std::min(texels.size(), begin + block));
      }
    });
  }
  for (std::thread& worker : workers) worker.join();

  // The gutter first, so that holes at a chart's border are inpainted from colours, not from the
  // empty background; further out stays empty.
  cv::Mat charts(size, size, CV_8UC1, cv::Scalar::all(0));
  for (const int texel : texels) charts.at<uchar>(texel / size, texel % size) = 255;
  grow_gutter(texture, found, charts, options.gutter);
  inpaint_rgba(texture, charts & ~found, options.inpaint_radius);
  return texture;
}

}  // namespace auvnet::geometry
