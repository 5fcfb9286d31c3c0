#pragma once
// Distortion of a UV map, per face: how the map from each 3D triangle to its UV triangle stretches
// area and angles. J is the 2 x 2 Jacobian in an orthonormal frame of the triangle, with singular
// values s1 >= s2, after dividing out each chart's overall scale (sqrt of its UV area over its 3D
// area; charts are separate images, so only the relative scale inside a chart matters):
//   area distortion  |ln(s1 s2)|   0 when every face keeps its share of the chart's area
//   angle distortion s1 / s2 - 1   0 for a conformal (angle-preserving) map
// An isometry up to scale has zero of both.
#include <Eigen/Core>
#include <vector>

namespace auvnet::eval {

struct FaceDistortion {
  Eigen::VectorXd area, angle;  // #F (NaN for faces left out: no 3D area, or a UV area of zero)
  Eigen::VectorXd weight;       // #F 3D area of each face
  std::vector<bool> flipped;    // #F UV orientation opposite to its chart's prevailing one
  std::vector<bool> collapsed;  // #F non-degenerate in 3D but of zero area in UV
};

//   V, F, UV, FUV as in a Mesh; face_chart #F chart of each face
FaceDistortion face_distortion(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV,
                               const Eigen::MatrixXi& FUV, const Eigen::VectorXi& face_chart);

struct FlipShare {
  double flipped = 0, collapsed = 0;  // shares of the surface (3D) area
};

// The shares of the area whose faces are flipped or collapsed in UV.
FlipShare flip_share(const FaceDistortion& distortion);

struct WeightedSummary {
  double mean = 0, p95 = 0;  // weighted mean and weighted 95th percentile over the finite values
};

// Area-weighted summary of values (NaN entries skipped).
WeightedSummary weighted_summary(const Eigen::VectorXd& values, const Eigen::VectorXd& weights);

}  // namespace auvnet::eval
