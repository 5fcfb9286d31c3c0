#include "auvnet/eval/uv_overlap.h"

#include <gtest/gtest.h>

namespace auvnet::eval {
namespace {

// Points of a planar patch at height z: the centres of a per_side x per_side grid over
// [x0, x0 + width] x [0, 1], each mapped to texture coordinate (x - x0 + u0, y): an isometry, so at
// 32 texels per side a texel spans 1/32 of the patch (diagonal 0.044 < 0.05) and never holds two
// far-apart points of one patch. Centres never lie on a texel border.
void add_patch(double z, double x0, double width, double u0, int per_side, std::vector<Eigen::Vector3d>& points,
               std::vector<Eigen::Vector2d>& tex) {
  for (int j = 0; j < per_side; ++j)
    for (int i = 0; i < per_side; ++i) {
      const double x = x0 + width * (i + 0.5) / per_side, y = (j + 0.5) / per_side;
      points.emplace_back(x, y, z);
      tex.emplace_back(x - x0 + u0, y);
    }
}

OverlapResult overlap_of(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector2d>& tex, int resolution) {
  Eigen::MatrixXd P(static_cast<Eigen::Index>(points.size()), 3), T(P.rows(), 2);
  for (size_t i = 0; i < points.size(); ++i) {
    P.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
    T.row(static_cast<Eigen::Index>(i)) = tex[i].transpose();
  }
  return texel_overlap(P, Eigen::VectorXi::Zero(P.rows()), T, 1, resolution);
}

TEST(TexelOverlap, AnInjectiveMapHasNone) {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> tex;
  add_patch(0.0, 0.0, 1.0, 0.0, 64, points, tex);
  const OverlapResult r = overlap_of(points, tex, 32);
  EXPECT_EQ(r.occupied, 32 * 32);
  EXPECT_EQ(r.overlapped, 0);
  EXPECT_DOUBLE_EQ(r.total, 0.0);
}

TEST(TexelOverlap, TwoPatchesFoldedOntoOneOverlapEverywhere) {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> tex;
  add_patch(0.0, 0.0, 1.0, 0.0, 64, points, tex);
  add_patch(1.0, 0.0, 1.0, 0.0, 64, points, tex);  // 1 apart in 3D, the same texels
  const OverlapResult r = overlap_of(points, tex, 32);
  EXPECT_EQ(r.occupied, 32 * 32);
  EXPECT_EQ(r.overlapped, 32 * 32);
  EXPECT_DOUBLE_EQ(r.per_chart[0], 1.0);
}

TEST(TexelOverlap, HalfFoldedPatchesOverlapOnTheSharedThird) {
  // Patch A covers u in [0, 0.5], patch B (far away) u in [0.25, 0.75]: occupied u in [0, 0.75],
  // overlapped u in [0.25, 0.5], i.e. one third of the occupied texels.
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> tex;
  add_patch(0.0, 0.0, 0.5, 0.0, 64, points, tex);
  add_patch(1.0, 0.0, 0.5, 0.25, 64, points, tex);
  // 32 texels per side: columns 0-15 hold A, 8-23 hold B.
  const OverlapResult r = overlap_of(points, tex, 32);
  EXPECT_EQ(r.occupied, 24 * 32);
  EXPECT_EQ(r.overlapped, 8 * 32);
  EXPECT_DOUBLE_EQ(r.total, 1.0 / 3.0);
}

}  // namespace
}  // namespace auvnet::eval
