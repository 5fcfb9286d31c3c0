#pragma once
// Colored oriented points sampled from a surface: the learner's input.
#include <Eigen/Core>

namespace auvnet::geometry {

using PointMatrix = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;
using ColorMatrix = Eigen::Matrix<float, Eigen::Dynamic, 4, Eigen::RowMajor>;

struct PointCloud {
  PointMatrix points;   // #P by 3 positions
  PointMatrix normals;  // #P by 3 unit normals
  ColorMatrix colors;   // #P by 4 RGBA in [0, 1]
  Eigen::VectorXi face; // #P index of the mesh face each point lies on

  Eigen::Index size() const { return points.rows(); }
};

}  // namespace auvnet::geometry
