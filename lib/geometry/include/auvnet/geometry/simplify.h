#pragma once
// Edge-collapse simplification of a closed manifold triangle mesh to a face budget, with CGAL's
// Garland-Heckbert (plane quadric) cost and placement.
#include <Eigen/Core>

namespace auvnet::geometry {

// Collapses edges, cheapest quadric error first, until at most `target_faces` faces remain.
// Placements that would flip a face normal are refused, and collapses keep the mesh 2-manifold,
// so a closed manifold input (as alpha_wrap makes) stays closed and manifold.
//   V             #V by 3 vertex positions
//   F             #F by 3 triangle indices into V, a closed 2-manifold
//   target_faces  face budget (> 0); an input already within it is returned unchanged
//   S_V           #S_V by 3 simplified vertex positions
//   S_F           #S_F by 3 simplified triangles, #S_F <= target_faces, same orientation as F
// Throws GeometryError when the budget is not positive or F is not a 2-manifold mesh.
void simplify(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, int target_faces, Eigen::MatrixXd& S_V,
              Eigen::MatrixXi& S_F);

}  // namespace auvnet::geometry
