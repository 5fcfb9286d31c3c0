// The prior registry and the two-chart priors (supplementary Sec. 2.1-2.5, plus vdrift-cars).
// Readings of ambiguous rules and the reasons for them: docs/priors.md.
//
// Thresholds are compared in single precision, the precision of the stored points: a coordinate
// stored as the threshold's float value lies on the threshold, and the paper's strict ">" puts it
// in the second chart.
#include "auvnet/geometry/prior.h"

#include <Eigen/Core>

#include "auvnet/geometry/error.h"
#include "prior_cars.h"
#include "prior_chairs.h"

namespace auvnet::geometry {

namespace {

// Throws GeometryError naming `shape` unless the cloud has one normal per point and every
// position and normal is finite (a prior never turns bad input into NaN targets).
void check_prior_input(const PointCloud& cloud, const std::string& shape) {
  if (cloud.normals.rows() != cloud.points.rows()) {
    throw GeometryError("shape '" + shape + "': prior needs one normal per point, got " +
                        std::to_string(cloud.points.rows()) + " points and " +
                        std::to_string(cloud.normals.rows()) + " normals");
  }
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    if (!cloud.points.row(i).allFinite() || !cloud.normals.row(i).allFinite()) {
      throw GeometryError("shape '" + shape + "': point " + std::to_string(i) +
                          " has a non-finite position or normal");
    }
  }
}

// Whether point p with unit normal n belongs to the "front" chart (mask column 0).
using FrontRule = bool (*)(const Eigen::RowVector3f& p, const Eigen::RowVector3f& n);

// Heads face +z: front when the normal is within 120 degrees of +z.
bool head_front(const Eigen::RowVector3f&, const Eigen::RowVector3f& n) { return n.z() > -0.5f; }

// Bodies face +z, up +y: front when the normal is within 120 degrees of the yz diagonal
// (0, 1, 1) / sqrt(2), i.e. n . (0, 1, 1) / sqrt(2) > -0.5  <=>  n_y + n_z > -sqrt(2) / 2.
// (float(sqrt(2) / 2) is written out so the threshold is one exact float.)
bool body_front(const Eigen::RowVector3f&, const Eigen::RowVector3f& n) {
  constexpr float kHalfSqrt2 = 0.70710678f;
  return n.y() + n.z() > -kHalfSqrt2;
}

// Animals face +z, up +y: the two charts are the +x and the -x side.
bool animal_front(const Eigen::RowVector3f&, const Eigen::RowVector3f& n) { return n.x() > 0.0f; }

// Cars, up +y: everything but the downward-facing surfaces (within 60 degrees of -y).
bool car_front(const Eigen::RowVector3f&, const Eigen::RowVector3f& n) { return n.y() > -0.5f; }

// ShapeNet cars: as car_front, but the upper half always goes to the front chart, whatever its
// normal (keeps inner layers of roofs and glass, and wrongly oriented faces, with the top).
bool shapenet_car_front(const Eigen::RowVector3f& p, const Eigen::RowVector3f& n) {
  return p.y() > 0.0f || car_front(p, n);
}

// Two-chart targets: masks column 0 is the front rule (basis generator 0), column 1 its
// complement; the UV target is the point's (u_axis, v_axis) coordinates. Nothing is taken from
// the whole shape.
//   cloud  #P points and unit normals in the dataset's normalised frame
//   returns masks #P by 2 one-hot, uv #P by 2
template <FrontRule front, int u_axis, int v_axis>
PriorTargets two_chart_prior(const PointCloud&, const PointCloud& cloud, const std::string&) {
  PriorTargets targets;
  targets.masks.resize(cloud.size(), 2);
  targets.uv.resize(cloud.size(), 2);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const float in_front = front(cloud.points.row(i), cloud.normals.row(i)) ? 1.0f : 0.0f;
    targets.masks(i, 0) = in_front;
    targets.masks(i, 1) = 1.0f - in_front;
    targets.uv(i, 0) = cloud.points(i, u_axis);
    targets.uv(i, 1) = cloud.points(i, v_axis);
  }
  return targets;
}

constexpr int kX = 0, kY = 1, kZ = 2;

}  // namespace

PriorTargets Prior::targets_at(const PointCloud& shape_points, const PointCloud& at, const std::string& shape) const {
  check_prior_input(shape_points, shape);
  if (&at != &shape_points) check_prior_input(at, shape);
  return rule(shape_points, at, shape);
}

const std::vector<Prior>& prior_table() {
  static const std::vector<Prior> table = {
      {"triplegangers-heads", 2, "(x, y)", "front chart if n_z > -0.5 (heads face +z, up +y)",
       &two_chart_prior<head_front, kX, kY>},
      {"renderpeople-bodies", 2, "(x, y)",
       "front chart if n . (0, 1, 1) / sqrt(2) > -0.5 (bodies face +z, up +y)",
       &two_chart_prior<body_front, kX, kY>},
      {"turbosquid-animals", 2, "(y, z)", "front chart if n_x > 0 (animals face +z, up +y)",
       &two_chart_prior<animal_front, kY, kZ>},
      {"turbosquid-cars", 2, "(x, z)", "front chart if n_y > -0.5 (cars face -z, up +y)",
       &two_chart_prior<car_front, kX, kZ>},
      {"shapenet-cars", 2, "(x, z)", "front chart if p_y > 0 or n_y > -0.5 (cars face +x, up +y)",
       &two_chart_prior<shapenet_car_front, kX, kZ>},
      {"shapenet-chairs", 4,
       "(p_x d, p_z d), d = sqrt(p_x^2 + p_z^2 + 4 (p_y - p_seat)^2) / "
       "sqrt(p_x^2 + p_z^2); (0, 0) on the axis",
       "charts a, b, c, d = m' m'', (1 - m') m'', m' (1 - m''), (1 - m')(1 - m''): m' = normal "
       "faces (0, p_max + 0.05, 0), m'' = p_y > p_seat - 0.2 (chairs face +x, up +y)",
       &chair_prior},
      // The VDrift game cars, normalised into the ShapeNet-car frame: the ShapeNet rule fits them
      // as it is (measurements in docs/priors.md).
      {"vdrift-cars", 2, "(x, z)",
       "the shapenet-cars rule: front chart if p_y > 0 or n_y > -0.5 (cars face +x, up +y)",
       &two_chart_prior<shapenet_car_front, kX, kZ>},
      // Beyond the paper: cars in the ShapeNet frame with a chart per side (prior_cars.h).
      {"cars-sides", 2,
       "(a x^, b y^) + c (1 - |z^|) nu: the side view, the rest unrolled around it by depth (x^, y^, z^ "
       "scaled to the shape's box; a, b, c a typical car's half extents)",
       "left chart if p_z lies above the box centre, right chart otherwise (cars face +x, up +y)",
       &car_sides_prior},
  };
  return table;
}

const Prior& find_prior(const std::string& name) {
  std::string known;
  for (const Prior& prior : prior_table()) {
    if (prior.name == name) return prior;
    known += (known.empty() ? "" : ", ") + prior.name;
  }
  throw GeometryError("unknown prior '" + name + "'; known priors: " + known);
}

}  // namespace auvnet::geometry
