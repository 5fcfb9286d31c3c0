#include "predicted_shape.h"

#include "auvnet/geometry/isosurface.h"

namespace auvnet::svr {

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
