#include "auvnet/geometry/wrap.h"

#include <CGAL/alpha_wrap_3.h>

#include <array>
#include <vector>

#include "auvnet/geometry/error.h"
#include "cgal_mesh.h"

namespace auvnet::geometry {

double bounding_box_diagonal(const Eigen::MatrixXd& V) {
  if (V.rows() == 0) return 0.0;
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

void alpha_wrap(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double alpha, double offset,
                Eigen::MatrixXd& W_V, Eigen::MatrixXi& W_F) {
  if (!(alpha > 0.0) || !(offset > 0.0)) throw GeometryError("alpha wrap: alpha and offset must be positive");
  if (F.rows() == 0) throw GeometryError("alpha wrap: the mesh has no faces");
  std::vector<cgal::Point> points;
  points.reserve(static_cast<size_t>(V.rows()));
  for (Eigen::Index i = 0; i < V.rows(); ++i) points.emplace_back(V(i, 0), V(i, 1), V(i, 2));
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(static_cast<size_t>(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const std::array<std::size_t, 3> face{static_cast<std::size_t>(F(f, 0)), static_cast<std::size_t>(F(f, 1)),
                                          static_cast<std::size_t>(F(f, 2))};
    // The wrap's oracle needs proper triangles; a degenerate one adds no surface anyway.
    if (!CGAL::collinear(points[face[0]], points[face[1]], points[face[2]])) faces.push_back(face);
  }
  if (faces.empty()) throw GeometryError("alpha wrap: every face is degenerate");
  cgal::SurfaceMesh wrap;
  CGAL::alpha_wrap_3(points, faces, alpha, offset, wrap);
  cgal::from_surface_mesh(wrap, W_V, W_F);
}

}  // namespace auvnet::geometry
