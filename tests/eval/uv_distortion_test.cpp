#include "auvnet/eval/uv_distortion.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace auvnet::eval {
namespace {

// An n x n grid of the unit square (2 n^2 faces, counter-clockwise seen from +z), then bent into
// 3D by `embed` (a map of (x, y)).
template <class Embed>
void grid(int n, Embed embed, Eigen::MatrixXd& V, Eigen::MatrixXi& F, Eigen::MatrixXd& flat) {
  V.resize((n + 1) * (n + 1), 3);
  flat.resize(V.rows(), 2);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      flat.row(j * (n + 1) + i) << double(i) / n, double(j) / n;
      V.row(j * (n + 1) + i) = embed(double(i) / n, double(j) / n).transpose();
    }
  F.resize(2 * n * n, 3);
  for (int j = 0, f = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      F.row(f++) << a, b, d;
      F.row(f++) << a, d, c;
    }
}

TEST(UvDistortion, IsometryUpToScaleHasNone) {
  Eigen::MatrixXd V, flat;
  Eigen::MatrixXi F;
  // The square folded along x = 0.5 (a grid line) by 70 degrees, then turned in space: every
  // triangle keeps its shape, so its unfolded square, rotated and scaled, is an isometry up to scale.
  const double fold = 70.0 * M_PI / 180.0;
  grid(8, [&](double x, double y) {
    return x <= 0.5 ? Eigen::Vector3d(x, y, 0) : Eigen::Vector3d(0.5 + (x - 0.5) * std::cos(fold), y, (x - 0.5) * std::sin(fold));
  }, V, F, flat);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  V = (V * turn.transpose()).eval();
  Eigen::MatrixXd UV(V.rows(), 2);
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(0.3).toRotationMatrix() * 0.4;
  for (Eigen::Index v = 0; v < V.rows(); ++v) UV.row(v) = (R * flat.row(v).transpose()).transpose();
  const FaceDistortion d = face_distortion(V, F, UV, F, Eigen::VectorXi::Zero(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    EXPECT_NEAR(d.area[f], 0.0, 1e-12);
    EXPECT_NEAR(d.angle[f], 0.0, 1e-12);
    EXPECT_FALSE(d.flipped[static_cast<size_t>(f)]);
  }
  EXPECT_NEAR(weighted_summary(d.area, d.weight).p95, 0.0, 1e-12);
}

TEST(UvDistortion, StretchIsAngleDistortionAndUnevenScaleIsAreaDistortion) {
  Eigen::MatrixXd V, flat;
  Eigen::MatrixXi F;
  grid(4, [](double x, double y) { return Eigen::Vector3d(x, y, 0); }, V, F, flat);
  // u = 2x: singular values 2 and 1, chart scale sqrt(2): s1 s2 = 1 (no area distortion), s1/s2 = 2.
  Eigen::MatrixXd UV = flat;
  UV.col(0) *= 2.0;
  const FaceDistortion stretch = face_distortion(V, F, UV, F, Eigen::VectorXi::Zero(F.rows()));
  EXPECT_NEAR(weighted_summary(stretch.area, stretch.weight).mean, 0.0, 1e-12);
  EXPECT_NEAR(weighted_summary(stretch.angle, stretch.weight).mean, 1.0, 1e-12);

  // Left half (x < 0.5) scaled by 1, right half by 3 in both directions (two separate islands):
  // conformal everywhere, area factors 1 and 9 against the chart's mean 5: |ln(1/5)| and |ln(9/5)|.
  UV = flat;
  Eigen::MatrixXi FUV = F;
  Eigen::MatrixXd UV2(2 * flat.rows(), 2);
  UV2 << flat, 3.0 * flat;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const double cx = (flat(F(f, 0), 0) + flat(F(f, 1), 0) + flat(F(f, 2), 0)) / 3;
    if (cx > 0.5) FUV.row(f).array() += static_cast<int>(flat.rows());
  }
  const FaceDistortion uneven = face_distortion(V, F, UV2, FUV, Eigen::VectorXi::Zero(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const bool right = FUV(f, 0) >= flat.rows();
    EXPECT_NEAR(uneven.area[f], std::abs(std::log(right ? 9.0 / 5.0 : 1.0 / 5.0)), 1e-12);
    EXPECT_NEAR(uneven.angle[f], 0.0, 1e-12);
  }
  const WeightedSummary area = weighted_summary(uneven.area, uneven.weight);
  EXPECT_NEAR(area.mean, 0.5 * (std::log(5.0) + std::log(9.0 / 5.0)), 1e-12);
  EXPECT_NEAR(area.p95, std::log(5.0), 1e-12);  // the larger value holds half the area
}

TEST(UvDistortion, MirroredFacesAreFlippedAndZeroAreaFacesCollapsed) {
  Eigen::MatrixXd V, flat;
  Eigen::MatrixXi F;
  grid(4, [](double x, double y) { return Eigen::Vector3d(x, y, 0); }, V, F, flat);
  Eigen::MatrixXi FUV = F;
  FUV.row(0) << F(0, 1), F(0, 0), F(0, 2);  // one face wound the other way in UV
  Eigen::MatrixXd UV = flat;
  const FaceDistortion d = face_distortion(V, F, UV, FUV, Eigen::VectorXi::Zero(F.rows()));
  EXPECT_TRUE(d.flipped[0]);
  for (Eigen::Index f = 1; f < F.rows(); ++f) EXPECT_FALSE(d.flipped[static_cast<size_t>(f)]);
  FUV.row(0) << F(0, 0), F(0, 0), F(0, 2);  // two corners at one UV: zero UV area
  const FaceDistortion c = face_distortion(V, F, UV, FUV, Eigen::VectorXi::Zero(F.rows()));
  EXPECT_TRUE(c.collapsed[0]);
  EXPECT_TRUE(std::isnan(c.area[0]));
}

}  // namespace
}  // namespace auvnet::eval
