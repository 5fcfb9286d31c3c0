// The four-chart car prior: a band over the profile and one chart per side and for the underside.
// Chart order and meaning: prior_cars.h.
#include "prior_cars.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "prior_check.h"

namespace auvnet::geometry {

namespace {

// Half extents (length, height, width) of a typical car in the unit cube: the medians of the 47
// VDrift cars (1 x 0.263 x 0.429). Every shape's box is scaled to this one.
constexpr float kHalfLength = 0.5f, kHalfHeight = 0.1315f, kHalfWidth = 0.2145f;
// A surface is a side's when its normal is within 60 degrees of +-z, the underside's when within
// 60 degrees of -y (the threshold of the paper's car rules).
constexpr float kSideNormal = 0.5f, kDownNormal = -0.5f;

enum Chart { kBand = 0, kLeft = 1, kRight = 2, kBottom = 3 };

// Arc length along the profile of the typical car's side view (a box of half extents a x b),
// measured from the middle of the roof, positive towards the front; (x, y) is the point in the
// box-scaled side view ([-1, 1]^2), projected radially onto the box's boundary. The underside
// continues the front and the rear until they meet below the middle, the one jump of the band
// (the underside proper is chart 3's).
float profile_arc_length(float x, float y) {
  constexpr float a = kHalfLength, b = kHalfHeight;
  const float ax = std::abs(x), ay = std::abs(y);
  if (ax == 0.0f && ay == 0.0f) return 0.0f;
  const float side = x < 0.0f ? -1.0f : 1.0f;
  if (y >= ax) return a * x / y;                              // roof: -a .. a
  if (ax >= ay) return side * (a + (1.0f - y / ax) * b);      // front or tail: down from the roof's edge
  return side * (a + 2.0f * b + (1.0f - ax / ay) * a);        // below the middle: on round the underside
}

}  // namespace

PriorTargets car_band_prior(const PointCloud& cloud, const std::string& shape) {
  check_prior_input(cloud, shape);
  PriorTargets targets;
  targets.masks = MaskMatrix::Zero(cloud.size(), 4);
  targets.uv.resize(cloud.size(), 2);
  if (cloud.size() == 0) return targets;
  const Eigen::RowVector3f lo = cloud.points.colwise().minCoeff(), hi = cloud.points.colwise().maxCoeff();
  const Eigen::RowVector3f centre = (lo + hi) / 2.0f;
  const Eigen::RowVector3f half = ((hi - lo) / 2.0f).cwiseMax(1e-6f);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const Eigen::RowVector3f p = (cloud.points.row(i) - centre).cwiseQuotient(half);  // box-scaled, [-1, 1]^3
    const Eigen::RowVector3f n = cloud.normals.row(i);
    const float x = p.x() * kHalfLength, y = p.y() * kHalfHeight, z = p.z() * kHalfWidth;
    Chart chart = kBand;
    if (std::abs(n.z()) > kSideNormal) chart = p.z() > 0.0f ? kLeft : kRight;
    else if (n.y() < kDownNormal && p.y() < 0.0f) chart = kBottom;
    targets.masks(i, chart) = 1.0f;
    switch (chart) {
      case kBand: targets.uv.row(i) << profile_arc_length(p.x(), p.y()), -z; break;
      case kLeft: targets.uv.row(i) << x, y; break;
      case kRight: targets.uv.row(i) << -x, y; break;
      case kBottom: targets.uv.row(i) << x, z; break;
    }
  }
  return targets;
}

}  // namespace auvnet::geometry
