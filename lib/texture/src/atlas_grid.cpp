#include "auvnet/texture/atlas_grid.h"

#include <cmath>

#include "auvnet/texture/error.h"

namespace auvnet::texture {

AtlasGrid atlas_grid(int charts) {
  if (charts <= 0) throw TextureError("an atlas needs at least one chart");
  AtlasGrid grid;
  grid.columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(charts)) - 1e-9));
  grid.rows = (charts + grid.columns - 1) / grid.columns;
  return grid;
}

Eigen::MatrixXd atlas_uvs(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV, const Eigen::VectorXi& face_chart,
                          const AtlasGrid& grid) {
  // The chart of each UV row (split_seams gives every row one chart).
  Eigen::VectorXi row_chart = Eigen::VectorXi::Constant(UV.rows(), -1);
  for (Eigen::Index f = 0; f < FUV.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      int& chart = row_chart[FUV(f, c)];
      if (chart >= 0 && chart != face_chart[f]) throw TextureError("atlas: a texture coordinate is shared by two charts");
      chart = face_chart[f];
    }
  }
  Eigen::MatrixXd UV_atlas = UV;
  for (Eigen::Index i = 0; i < UV.rows(); ++i) {
    if (row_chart[i] < 0) continue;
    // v = 0 is the bottom of the image, and row 0 of the grid the top.
    UV_atlas(i, 0) = (grid.column(row_chart[i]) + UV(i, 0)) / grid.columns;
    UV_atlas(i, 1) = (grid.rows - 1 - grid.row(row_chart[i]) + UV(i, 1)) / grid.rows;
  }
  return UV_atlas;
}

cv::Mat compose_atlas(const std::vector<cv::Mat>& images, const AtlasGrid& grid) {
  if (images.empty()) throw TextureError("an atlas needs at least one chart image");
  const int w = images[0].cols, h = images[0].rows;
  cv::Mat atlas(h * grid.rows, w * grid.columns, images[0].type(), cv::Scalar::all(0));
  for (size_t k = 0; k < images.size(); ++k) {
    if (images[k].size() != images[0].size() || images[k].type() != images[0].type()) {
      throw TextureError("atlas: the chart images differ in size or type");
    }
    const int chart = static_cast<int>(k);
    images[k].copyTo(atlas(cv::Rect(grid.column(chart) * w, grid.row(chart) * h, w, h)));
  }
  return atlas;
}

}  // namespace auvnet::texture
