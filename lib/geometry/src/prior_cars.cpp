// The car prior with a chart per side: the side views, with the rest unrolled around them by
// depth. Charts and formula: prior_cars.h.
#include "prior_cars.h"

#include <Eigen/Core>
#include <cmath>


namespace auvnet::geometry {

namespace {

// Half extents (length, height, width) of a typical car in the unit cube: the medians of the 47
// VDrift cars (1 x 0.263 x 0.429). Every shape's box is scaled to this one.
constexpr float kHalfLength = 0.5f, kHalfHeight = 0.1315f, kHalfWidth = 0.2145f;

// The unit outward normal, in the side view's real units, of the rounded box |x|^4 + |y|^4 = r
// through the box-scaled point (x, y): the gradient (x^3 / a, y^3 / b), normalised; 0 at the centre.
Eigen::Vector2f outward(float x, float y) {
  const Eigen::Vector2f g(x * x * x / kHalfLength, y * y * y / kHalfHeight);
  const float length = g.norm();
  return length > 0.0f ? Eigen::Vector2f(g / length) : Eigen::Vector2f::Zero();
}

}  // namespace

PriorTargets car_sides_prior(const PointCloud& shape_points, const PointCloud& cloud, const std::string&) {
  PriorTargets targets;
  targets.masks.resize(cloud.size(), 2);
  targets.uv.resize(cloud.size(), 2);
  if (cloud.size() == 0 || shape_points.size() == 0) return targets;
  const Eigen::RowVector3f lo = shape_points.points.colwise().minCoeff(), hi = shape_points.points.colwise().maxCoeff();
  const Eigen::RowVector3f centre = (lo + hi) / 2.0f;
  const Eigen::RowVector3f half = ((hi - lo) / 2.0f).cwiseMax(1e-6f);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    // box-scaled, [-1, 1]^3 for the shape's own points
    const Eigen::RowVector3f p = (cloud.points.row(i) - centre).cwiseQuotient(half);
    const float left = p.z() > 0.0f ? 1.0f : 0.0f;
    targets.masks(i, 0) = left;
    targets.masks(i, 1) = 1.0f - left;
    const float depth = kHalfWidth * (1.0f - std::abs(p.z()));
    const Eigen::Vector2f uv = Eigen::Vector2f(kHalfLength * p.x(), kHalfHeight * p.y()) + depth * outward(p.x(), p.y());
    targets.uv.row(i) = uv.transpose();
  }
  return targets;
}

}  // namespace auvnet::geometry
