#pragma once
// Private: an AABB tree over the triangles of a mesh (CGAL, Epick) for closest-point and
// line queries, safe to query from several threads once built.
#include <Eigen/Core>
#include <memory>
#include <optional>

namespace auvnet::geometry {

class TriangleTree {
 public:
  struct Hit {
    int face = -1;            // row of F
    Eigen::Vector3d point;    // on that face
    double distance = 0.0;    // from the query point
  };

  // V #V by 3, F #F by 3; degenerate triangles are left out (they have no surface to hit).
  TriangleTree(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);
  ~TriangleTree();
  TriangleTree(const TriangleTree&) = delete;
  TriangleTree& operator=(const TriangleTree&) = delete;

  // The closest point of any triangle to p.
  Hit closest(const Eigen::Vector3d& p) const;

  // Of the crossings of the segment p - reach d .. p + reach d (d unit), the one nearest p.
  std::optional<Hit> nearest_along(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double reach) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace auvnet::geometry
