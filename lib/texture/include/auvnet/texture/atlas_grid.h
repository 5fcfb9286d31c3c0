#pragma once
// All chart images of a shape packed into one atlas image, for viewers and formats that want a
// single texture: 2 charts side by side, 3 or 4 in quadrants, n in a grid of ceil(sqrt(n))
// columns, each chart keeping its own image's size.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace auvnet::texture {

struct AtlasGrid {
  int columns = 1, rows = 1;
  // The cell of chart k: column k % columns, row k / columns (row 0 at the top of the atlas).
  int column(int chart) const { return chart % columns; }
  int row(int chart) const { return chart / columns; }
};

// The grid for `charts` charts.
AtlasGrid atlas_grid(int charts);

// Texture coordinates of the atlas: each face's chart coordinates moved into its chart's cell.
//   UV, FUV     #UV by 2 chart coordinates in [0, 1], #F by 3 indices
//   face_chart  #F chart of each face
//   returns     #UV by 2 atlas coordinates (FUV indexes them unchanged); throws TextureError when
//               a UV row is used by two charts (split_seams never does that)
Eigen::MatrixXd atlas_uvs(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV, const Eigen::VectorXi& face_chart,
                          const AtlasGrid& grid);

// The atlas image: chart k's image (all the same size and type) in its cell; empty cells black.
cv::Mat compose_atlas(const std::vector<cv::Mat>& images, const AtlasGrid& grid);

}  // namespace auvnet::texture
