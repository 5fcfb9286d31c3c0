#include "triangle_tree.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <iterator>
#include <vector>

#include "auvnet/geometry/error.h"
#include "cgal_mesh.h"

namespace auvnet::geometry {

using Triangle = cgal::Kernel::Triangle_3;
using Triangles = std::vector<Triangle>;
using Primitive = CGAL::AABB_triangle_primitive<cgal::Kernel, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<cgal::Kernel, Primitive>>;

struct TriangleTree::Impl {
  Triangles triangles;
  std::vector<int> face;  // row of F of each triangle
  Tree tree;
};

namespace {

cgal::Point point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
Eigen::Vector3d vector(const cgal::Point& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

TriangleTree::TriangleTree(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) : impl_(std::make_unique<Impl>()) {
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Triangle t(point(V.row(F(f, 0))), point(V.row(F(f, 1))), point(V.row(F(f, 2))));
    if (t.is_degenerate()) continue;
    impl_->triangles.push_back(t);
    impl_->face.push_back(static_cast<int>(f));
  }
  if (impl_->triangles.empty()) throw GeometryError("every triangle of the mesh is degenerate");
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  // Build now, not lazily on the first query, so that concurrent queries only read.
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
}

TriangleTree::~TriangleTree() = default;

TriangleTree::Hit TriangleTree::closest(const Eigen::Vector3d& p) const {
  const auto [q, id] = impl_->tree.closest_point_and_primitive(point(p));
  const Eigen::Vector3d on_face = vector(q);
  return {impl_->face[static_cast<size_t>(id - impl_->triangles.cbegin())], on_face, (on_face - p).norm()};
}

std::optional<TriangleTree::Hit> TriangleTree::nearest_along(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                                                             double reach) const {
  const cgal::Kernel::Segment_3 segment(point(p - reach * d), point(p + reach * d));
  std::vector<Tree::Intersection_and_primitive_id<cgal::Kernel::Segment_3>::Type> crossings;
  impl_->tree.all_intersections(segment, std::back_inserter(crossings));
  std::optional<Hit> best;
  for (const auto& [object, id] : crossings) {
    // A segment lying in a triangle's plane crosses it along a segment: take its nearer end.
    Eigen::Vector3d at;
    if (const auto* q = boost::get<cgal::Point>(&object)) {
      at = vector(*q);
    } else if (const auto* s = boost::get<cgal::Kernel::Segment_3>(&object)) {
      const Eigen::Vector3d a = vector(s->source()), b = vector(s->target());
      at = (a - p).norm() < (b - p).norm() ? a : b;
    } else {
      continue;
    }
    const double distance = (at - p).norm();
    if (!best || distance < best->distance) {
      best = Hit{impl_->face[static_cast<size_t>(id - impl_->triangles.cbegin())], at, distance};
    }
  }
  return best;
}

}  // namespace auvnet::geometry
