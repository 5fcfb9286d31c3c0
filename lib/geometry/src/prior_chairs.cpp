// The ShapeNet chairs prior (supplementary Sec. 2.6): four charts from a normal-based split and a
// height split at the seat, and a radial UV target that unrolls the chair around the vertical
// axis from the seat outwards. Chart order and meaning: prior_chairs.h.
#include "prior_chairs.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "auvnet/geometry/error.h"

namespace auvnet::geometry {

namespace {

// The paper's constants, in the chairs' unit-cube frame.
constexpr float kColumnMaxX = 0.1f;     // seat column: 0 < x < 0.1
constexpr float kColumnHalfZ = 0.05f;   // seat column: -0.05 < z < 0.05
constexpr double kViewAboveTop = 0.05;  // p_y' = p_y - p_max - 0.05
constexpr float kSeatBand = 0.2f;       // m'' = p_y > p_seat - 0.2
// The seat column grown up to 32 times (3.2 by 3.2) covers the whole unit cube.
constexpr float kMaxWiden = 32.0f;

// Whether p lies in the seat column 0 < x < 0.1, -0.05 < z < 0.05 grown `widen` times about its
// centre line (x = 0.05, z = 0); widen = 1 is the paper's column.
bool in_seat_column(const Eigen::RowVector3f& p, float widen) {
  const float half_x = kColumnMaxX / 2.0f;  // written as bounds so widen = 1 compares as the paper does
  const float lo_x = half_x - widen * half_x, hi_x = half_x + widen * half_x, half_z = widen * kColumnHalfZ;
  return p.x() > lo_x && p.x() < hi_x && p.z() > -half_z && p.z() < half_z;
}

// m': whether the surface at p faces the view point (0, p_max + 0.05, 0) just above the chair,
// i.e. (p_x, p_y', p_z) . n < 0. Accumulated in double so nearly grazing normals get the right
// sign; exactly grazing (0) gives 0, as the paper's strict "<" says.
bool faces_view_point(const Eigen::RowVector3f& p, const Eigen::RowVector3f& n, float top) {
  const Eigen::RowVector3d shifted(p.x(), double(p.y()) - double(top) - kViewAboveTop, p.z());
  return shifted.dot(n.cast<double>()) < 0.0;
}

// The radial target t = (p_x d, p_z d): the horizontal direction of p scaled to the length
// sqrt(r^2 + 4 (p_y - p_seat)^2), r = sqrt(p_x^2 + p_z^2), which is the paper's formula written
// without the division by r that overflows near the axis. On the axis (r == 0) the direction is
// undefined: approaching along the surface, the limits lie on the circle of radius
// 2 |p_y - p_seat| in opposite pairs (the whole circle for a horizontal surface), so their mean,
// (0, 0), is the value with the least mean-square error to them; it is also the true limit at
// seat height.
//   returns 1 by 2 target, finite for finite input
Eigen::RowVector2f radial_uv(const Eigen::RowVector3f& p, float seat) {
  const double r = std::hypot(double(p.x()), double(p.z()));  // exact zero only on the axis
  if (r == 0.0) return Eigen::RowVector2f::Zero();
  const double length = std::hypot(r, 2.0 * (double(p.y()) - double(seat)));
  const Eigen::RowVector2d direction = Eigen::RowVector2d(p.x(), p.z()) / r;
  return (direction * length).cast<float>();
}

}  // namespace

SeatHeight chair_seat_height(const PointCloud& cloud, const std::string& shape) {
  // A chair with a hole or a gap where the column stands (a ring seat, slats, a sling) has its
  // seat around the column: growing the column until it meets the surface finds the seat's
  // nearest rim, the highest place a sitter's weight rests on near the centre. Each doubling is
  // tried in turn so the paper's column wins whenever it holds a point.
  for (float widen = 1.0f; widen <= kMaxWiden; widen *= 2.0f) {
    bool found = false;
    float seat = -std::numeric_limits<float>::infinity();
    for (Eigen::Index i = 0; i < cloud.size(); ++i) {
      const Eigen::RowVector3f p = cloud.points.row(i);
      if (!in_seat_column(p, widen)) continue;
      seat = std::max(seat, p.y());
      found = true;
    }
    if (found) return {seat, widen};
  }
  throw GeometryError("shape '" + shape + "': the shapenet-chairs prior finds no point to take the seat height from " +
                      "(the shape has no points)");
}

PriorTargets chair_prior(const PointCloud& shape_points, const PointCloud& cloud, const std::string& shape) {
  const SeatHeight seat_height = chair_seat_height(shape_points, shape);  // non-empty from here on
  const float seat = seat_height.y;
  const float top = shape_points.points.col(1).maxCoeff();
  const float band_bottom = seat - kSeatBand;

  PriorTargets targets;
  if (seat_height.widen > 1.0f) {
    targets.note = "no point in the seat column 0 < x < 0.1, -0.05 < z < 0.05 (a hole or a gap in the seat, or "
                   "a chair not facing +x?): the seat height " + std::to_string(seat) +
                   " is taken from the column grown " + std::to_string(int(seat_height.widen)) + " times about its centre";
  }
  targets.masks.resize(cloud.size(), 4);
  targets.uv.resize(cloud.size(), 2);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const Eigen::RowVector3f p = cloud.points.row(i);
    const float m1 = faces_view_point(p, cloud.normals.row(i), top) ? 1.0f : 0.0f;  // m'
    const float m2 = p.y() > band_bottom ? 1.0f : 0.0f;                             // m''
    targets.masks(i, 0) = m1 * m2;                                                  // a
    targets.masks(i, 1) = (1.0f - m1) * m2;                                         // b
    targets.masks(i, 2) = m1 * (1.0f - m2);                                         // c
    targets.masks(i, 3) = (1.0f - m1) * (1.0f - m2);                                // d
    targets.uv.row(i) = radial_uv(p, seat);
  }
  return targets;
}

}  // namespace auvnet::geometry
