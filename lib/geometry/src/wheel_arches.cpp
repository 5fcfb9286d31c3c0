// Wheel arches from the lower edge of a car's outer skin seen from the side (wheel_arches.h).
#include "wheel_arches.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace auvnet::geometry {

namespace {

constexpr int kSlices = 200;            // along the car
constexpr int kLevels = 100;            // up the car
constexpr float kOuterSkin = 0.75f;     // outer skin: at least this share of the half width out
constexpr float kSearchHeight = 0.7f;   // arches lie in the lower 70 % of the car
constexpr float kRaised = 0.02f;        // an arch lifts the edge this share of the length above the sill
constexpr float kMinWidth = 0.09f, kMaxWidth = 0.26f;  // an arch's width, shares of the length
constexpr float kMaxWidthRatio = 1.43f;                // front and rear arch alike
const float kNone = std::numeric_limits<float>::quiet_NaN();

struct Arch {
  float x = 0.0f, centre_height = 0.0f, width = 0.0f;  // in the shape's units, from the box's low corner
};

// The longest run of raised slices (no outer skin in the lower part, or its edge above `raised`)
// within slices [first, last), as an arch, if it has a wheel arch's width.
std::optional<Arch> longest_raised_run(const std::vector<float>& edge, int first, int last, float raised,
                                       float length) {
  int best_start = 0, best_end = 0, start = -1;
  for (int s = first; s <= last; ++s) {
    const bool up = s < last && (std::isnan(edge[s]) || edge[s] > raised);
    if (up && start < 0) start = s;
    if (!up && start >= 0) {
      if (s - start > best_end - best_start) best_start = start, best_end = s;
      start = -1;
    }
  }
  const float slice = length / kSlices, width = (best_end - best_start) * slice;
  if (width < kMinWidth * length || width > kMaxWidth * length) return std::nullopt;
  float top = kNone;
  for (int s = best_start; s < best_end; ++s)
    if (!std::isnan(edge[s])) top = std::isnan(top) ? edge[s] : std::max(top, edge[s]);
  if (std::isnan(top)) top = raised + width / 2;  // no skin above the run at all: a half circle
  // The circle through (+-width / 2, raised) and (0, top): its centre's height c solves
  // (top - c)^2 = (width / 2)^2 + (raised - c)^2.
  const float centre = top > raised ? (top * top - raised * raised - width * width / 4) / (2 * (top - raised)) : raised;
  return Arch{(best_start + best_end) / 2.0f * slice, centre, width};
}

}  // namespace

std::optional<WheelArches> find_wheel_arches(const PointCloud& cloud) {
  if (cloud.size() == 0) return std::nullopt;
  const Eigen::RowVector3f lo = cloud.points.colwise().minCoeff(), hi = cloud.points.colwise().maxCoeff();
  const float length = hi.x() - lo.x(), height = hi.y() - lo.y(), half_width = (hi.z() - lo.z()) / 2;
  if (length <= 0.0f || height <= 0.0f || half_width <= 0.0f) return std::nullopt;
  const float middle_z = (lo.z() + hi.z()) / 2;

  // The lowest level of each slice where the outer skin shows, as a height above the box's bottom.
  std::vector<int> lowest(kSlices, kLevels);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const Eigen::RowVector3f p = cloud.points.row(i);
    if (std::abs(p.z() - middle_z) <= kOuterSkin * half_width) continue;
    const int s = std::clamp(static_cast<int>((p.x() - lo.x()) / length * kSlices), 0, kSlices - 1);
    const int l = std::clamp(static_cast<int>((p.y() - lo.y()) / height * kLevels), 0, kLevels - 1);
    lowest[s] = std::min(lowest[s], l);
  }
  std::vector<float> edge(kSlices, kNone);
  for (int s = 0; s < kSlices; ++s)
    if (lowest[s] < kSearchHeight * kLevels) edge[s] = lowest[s] * height / kLevels;

  // The sill: the lower quartile of the edge over the middle 80 % of the car (between and around
  // the arches, below the bumpers' upswept ends).
  std::vector<float> middle;
  for (int s = kSlices / 10; s < kSlices * 9 / 10; ++s)
    if (!std::isnan(edge[s])) middle.push_back(edge[s]);
  if (middle.empty()) return std::nullopt;
  std::nth_element(middle.begin(), middle.begin() + middle.size() / 4, middle.end());
  const float raised = middle[middle.size() / 4] + kRaised * length;

  const auto rear = longest_raised_run(edge, kSlices * 3 / 100, kSlices * 48 / 100, raised, length);
  const auto front = longest_raised_run(edge, kSlices * 52 / 100, kSlices * 97 / 100, raised, length);
  if (!rear || !front) return std::nullopt;
  const float ratio = rear->width / front->width;
  if (ratio > kMaxWidthRatio || ratio < 1.0f / kMaxWidthRatio) return std::nullopt;
  auto scaled = [](float offset, float extent) { return 2.0f * offset / extent - 1.0f; };  // to [-1, 1]
  return WheelArches{scaled(rear->x, length), scaled(front->x, length),
                     scaled((rear->centre_height + front->centre_height) / 2, height)};
}

}  // namespace auvnet::geometry
