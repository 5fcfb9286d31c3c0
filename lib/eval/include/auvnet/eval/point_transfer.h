#pragma once
// Labels carried from one shape's points to another's by nearest points: in the normalised 3D
// frame (the `nearest` baseline), in each shape's own box scaled to the unit cube per axis
// (`nearest-box`, with unit_box), and in aligned texture space within each chart (`learned-uv`).
// Only labelled source points (label >= 0) carry labels, as only labelled faces reach the
// exemplar's label images.
#include <Eigen/Core>

namespace auvnet::eval {

// The points in their own bounding box scaled to the unit cube per axis, (p - min) / (max - min);
// an axis of no extent maps to 0.5.
//   points  #P by 3
// Returns #P by 3 in [0, 1]^3.
Eigen::MatrixXd unit_box(const Eigen::MatrixXd& points);

// For each `to` point, the label of the nearest labelled `from` point (Euclidean, in 3D).
//   from_points  #F by 3, from_labels #F (-1: unlabelled, never carried)
//   to_points    #T by 3
// Returns #T labels; all -1 when no `from` point is labelled. Throws EvalError on mismatched sizes.
Eigen::VectorXi nearest_labels(const Eigen::MatrixXd& from_points, const Eigen::VectorXi& from_labels,
                               const Eigen::MatrixXd& to_points);

// For each `to` point, the label of the nearest labelled `from` point among the `from` points of
// the same chart, in texture coordinates (2 columns) or in texture coordinates and a 3D position
// (5 columns, texture_and_box); a `to` point whose chart holds no labelled `from` point takes the
// label of the nearest one over all charts.
//   from_chart #F chart (>= 0), from_coords #F by 2 or 5, from_labels #F (-1: unlabelled, never carried)
//   to_chart   #T chart (>= 0), to_coords   #T by the same columns
// Returns #T labels; all -1 when no `from` point is labelled. Throws EvalError on mismatched sizes
// or a negative chart.
Eigen::VectorXi chart_nearest_labels(const Eigen::VectorXi& from_chart, const Eigen::MatrixXd& from_coords,
                                     const Eigen::VectorXi& from_labels, const Eigen::VectorXi& to_chart,
                                     const Eigen::MatrixXd& to_coords);

// Each point's texture coordinates beside its position in its shape's unit box (unit_box): the
// coordinates of `learned-box`, where the aligned map and the 3D frame each break the other's ties.
// Both parts span about [0, 1], so neither outweighs the other.
//   tex #P by 2, points #P by 3. Returns #P by 5.
Eigen::MatrixXd texture_and_box(const Eigen::MatrixXd& tex, const Eigen::MatrixXd& points);

}  // namespace auvnet::eval
