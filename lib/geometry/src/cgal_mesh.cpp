#include "cgal_mesh.h"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <array>
#include <vector>

namespace auvnet::geometry::cgal {

namespace PMP = CGAL::Polygon_mesh_processing;

SurfaceMesh to_surface_mesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::vector<Point> points;
  points.reserve(static_cast<size_t>(V.rows()));
  for (Eigen::Index i = 0; i < V.rows(); ++i) points.emplace_back(V(i, 0), V(i, 1), V(i, 2));
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(static_cast<size_t>(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    polygons.push_back({static_cast<std::size_t>(F(f, 0)), static_cast<std::size_t>(F(f, 1)),
                        static_cast<std::size_t>(F(f, 2))});
  }
  PMP::repair_polygon_soup(points, polygons);
  PMP::orient_polygon_soup(points, polygons);
  SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return mesh;
}

void from_surface_mesh(const SurfaceMesh& mesh, Eigen::MatrixXd& V, Eigen::MatrixXi& F) {
  // Surface_mesh keeps removed elements until collect_garbage: index by a dense renumbering.
  std::vector<int> index(mesh.num_vertices(), -1);  // num_vertices counts removed ones too
  V.resize(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  int next = 0;
  for (const auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    V.row(next) << p.x(), p.y(), p.z();
    index[v.idx()] = next++;
  }
  F.resize(static_cast<Eigen::Index>(mesh.number_of_faces()), 3);
  int row = 0;
  for (const auto f : mesh.faces()) {
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) F(row, k++) = index[v.idx()];
    ++row;
  }
}

}  // namespace auvnet::geometry::cgal
