#pragma once
// Private: the CGAL types of the geometry layer (Epick: exact predicates, inexact constructions,
// which is all wrapping, simplification and distance queries need) and conversions to and from
// the libigl-style matrices of the public headers.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Core>

namespace auvnet::geometry::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

// A polygon mesh of any triangle soup: duplicated and degenerate faces are dropped and
// non-manifold vertices split (CGAL's soup repair), so a game mesh with several shells converts.
//   V  #V by 3 vertex positions
//   F  #F by 3 triangle indices into V
SurfaceMesh to_surface_mesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

// The vertices and triangles of `mesh`, renumbered densely.
//   V  #V by 3 vertex positions
//   F  #F by 3 triangle indices into V, in the mesh's orientation
void from_surface_mesh(const SurfaceMesh& mesh, Eigen::MatrixXd& V, Eigen::MatrixXi& F);

}  // namespace auvnet::geometry::cgal
