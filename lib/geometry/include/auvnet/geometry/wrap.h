#pragma once
// A watertight, 2-manifold wrap of any triangle soup (several shells, open boundaries, duplicated
// faces) by CGAL's 3D alpha wrapping: one closed surface around everything, at most `offset`
// outside the input and following it into cavities wider than about `alpha`.
#include <Eigen/Core>

namespace auvnet::geometry {

// Length of the diagonal of the axis-aligned bounding box of the vertices.
//   V  #V by 3 vertex positions
double bounding_box_diagonal(const Eigen::MatrixXd& V);

// Wraps the triangles (V, F) in a closed, oriented (outward), 2-manifold triangle mesh.
//   V       #V by 3 vertex positions
//   F       #F by 3 triangle indices into V (any soup; degenerate faces are ignored)
//   alpha   radius of the ball that may not pass through the wrap: smaller follows more detail
//           and gives more faces
//   offset  distance of the wrap from the input (both > 0, in the units of V)
//   W_V     #W_V by 3 wrap vertex positions
//   W_F     #W_F by 3 wrap triangles, counter-clockwise seen from outside
// Throws GeometryError when alpha or offset is not positive or (V, F) has no faces.
void alpha_wrap(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double alpha, double offset,
                Eigen::MatrixXd& W_V, Eigen::MatrixXi& W_F);

}  // namespace auvnet::geometry
