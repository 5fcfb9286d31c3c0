#include "predicted_shape.h"

#include "auvnet/geometry/isosurface.h"
#include "auvnet/svr/error.h"

namespace auvnet::svr {

void check_occupancy_resolution(int resolution) {
  if (resolution < 8 || resolution > 512) throw SvrError("the occupancy resolution must be from 8 to 512");
}

void check_model_fits_run(const SvrModel& model, const std::filesystem::path& model_file,
                          const texture::SurfaceMapper& mapper, const std::filesystem::path& run) {
  if (model.layout().charts != mapper.charts() || model.layout().shape_code != mapper.code_size()) {
    throw SvrError(model_file.string() + ": made for a run of " + std::to_string(model.layout().charts) + " charts and " +
                   std::to_string(model.layout().shape_code) + "-value codes, not for " + run.string() + " (" +
                   std::to_string(mapper.charts()) + " charts, " + std::to_string(mapper.code_size()) + ")");
  }
}

geometry::Mesh predicted_mesh(const SvrModel& model, const Eigen::VectorXf& code, int resolution) {
  return geometry::isosurface(model.occupancy(code, resolution), resolution, 0.5f);
}

texture::AlignedShape dressed_shape(const geometry::Mesh& mesh, const texture::AlignedUvs& uvs,
                                    const std::vector<cv::Mat>& charts) {
  std::vector<texture::ChartTexture> textures;
  for (const cv::Mat& rgba : charts) textures.push_back({rgba, cv::Mat()});
  return texture::textured_shape(mesh, uvs, std::move(textures));
}

}  // namespace auvnet::svr
