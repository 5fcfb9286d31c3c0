// The car prior with a chart per side: the side views, with the rest unrolled around them by
// depth. Charts and formula: prior_cars.h.
#include "prior_cars.h"

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>

#include "prior_check.h"
#include "wheel_arches.h"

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

// Where a typical car's wheels sit in its box scaled to [-1, 1]: the medians over the 47 VDrift
// cars of what find_wheel_arches finds (32 cars with both arches found and alike).
constexpr float kRearWheelX = -0.585f, kFrontWheelX = 0.605f, kWheelCentreY = -0.765f;

// The piecewise-linear map of [-1, 1] that takes each knot to its target (both increasing).
template <size_t N>
float piecewise(float v, const std::array<float, N>& knots, const std::array<float, N>& targets) {
  size_t k = 1;
  while (k + 1 < N && v > knots[k]) ++k;
  const float t = (v - knots[k - 1]) / (knots[k] - knots[k - 1]);
  return targets[k - 1] + t * (targets[k] - targets[k - 1]);
}

// move_wheels: the box-scaled positions are warped along the car and up, piecewise linearly, so
// that the wheel arches found land on a typical car's (when both are found).
PriorTargets side_view_targets(const PointCloud& cloud, const std::string& shape, bool move_wheels) {
  check_prior_input(cloud, shape);
  PriorTargets targets;
  targets.masks.resize(cloud.size(), 2);
  targets.uv.resize(cloud.size(), 2);
  if (cloud.size() == 0) return targets;
  const std::optional<WheelArches> wheels = move_wheels ? find_wheel_arches(cloud) : std::nullopt;
  const Eigen::RowVector3f lo = cloud.points.colwise().minCoeff(), hi = cloud.points.colwise().maxCoeff();
  const Eigen::RowVector3f centre = (lo + hi) / 2.0f;
  const Eigen::RowVector3f half = ((hi - lo) / 2.0f).cwiseMax(1e-6f);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    Eigen::RowVector3f p = (cloud.points.row(i) - centre).cwiseQuotient(half);  // box-scaled, [-1, 1]^3
    if (wheels) {
      p.x() = piecewise<4>(p.x(), {-1.0f, wheels->rear_x, wheels->front_x, 1.0f}, {-1.0f, kRearWheelX, kFrontWheelX, 1.0f});
      p.y() = piecewise<3>(p.y(), {-1.0f, wheels->centre_y, 1.0f}, {-1.0f, kWheelCentreY, 1.0f});
    }
    const float left = p.z() > 0.0f ? 1.0f : 0.0f;
    targets.masks(i, 0) = left;
    targets.masks(i, 1) = 1.0f - left;
    const float depth = kHalfWidth * (1.0f - std::abs(p.z()));
    const Eigen::Vector2f uv = Eigen::Vector2f(kHalfLength * p.x(), kHalfHeight * p.y()) + depth * outward(p.x(), p.y());
    targets.uv.row(i) = uv.transpose();
  }
  return targets;
}

}  // namespace

PriorTargets car_sides_prior(const PointCloud& cloud, const std::string& shape) {
  return side_view_targets(cloud, shape, false);
}

PriorTargets car_wheels_prior(const PointCloud& cloud, const std::string& shape) {
  return side_view_targets(cloud, shape, true);
}

}  // namespace auvnet::geometry
