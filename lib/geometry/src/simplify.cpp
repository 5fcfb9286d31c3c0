#include "auvnet/geometry/simplify.h"

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <vector>

#include "auvnet/geometry/error.h"
#include "cgal_mesh.h"

namespace auvnet::geometry {

namespace SMS = CGAL::Surface_mesh_simplification;
namespace PMP = CGAL::Polygon_mesh_processing;

void simplify(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, int target_faces, Eigen::MatrixXd& S_V,
              Eigen::MatrixXi& S_F) {
  if (target_faces <= 0) throw GeometryError("simplify: the face budget must be positive");
  if (F.rows() <= target_faces) {
    S_V = V;
    S_F = F;
    return;
  }
  // Built directly (no soup repair): the input's orientation and connectivity are kept as given.
  std::vector<cgal::Point> points;
  for (Eigen::Index i = 0; i < V.rows(); ++i) points.emplace_back(V(i, 0), V(i, 1), V(i, 2));
  std::vector<std::vector<std::size_t>> polygons;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    polygons.push_back({static_cast<std::size_t>(F(f, 0)), static_cast<std::size_t>(F(f, 1)),
                        static_cast<std::size_t>(F(f, 2))});
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) throw GeometryError("simplify: the mesh is not 2-manifold");
  cgal::SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);

  using Policies = SMS::GarlandHeckbert_plane_policies<cgal::SurfaceMesh, cgal::Kernel>;
  Policies policies(mesh);
  const SMS::Bounded_normal_change_placement<Policies::Get_placement> placement(policies.get_placement());
  // On a closed triangle mesh E = 3F/2; the predicate stops once fewer edges than this remain.
  const SMS::Count_stop_predicate<cgal::SurfaceMesh> stop(static_cast<std::size_t>(target_faces) * 3 / 2);
  SMS::edge_collapse(mesh, stop, CGAL::parameters::get_cost(policies.get_cost()).get_placement(placement));
  cgal::from_surface_mesh(mesh, S_V, S_F);
}

}  // namespace auvnet::geometry
