// The ShapeNet chairs prior (supplementary Sec. 2.6) on a synthetic chair with a known seat height:
// seat slab, back and four legs sampled on a grid with outward normals, facing +x, up +y, in the
// unit cube. Expected values are worked out by hand from the paper's formulas.
#include "prior_chairs.h"  // the seat height, internal to the library

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "auvnet/geometry/error.h"
#include "test_meshes.h"
#include "auvnet/geometry/prior.h"

namespace auvnet::geometry {
namespace {

using test::cloud_of;
using test::Sample;
using test::v3;

// Grid samples (spacing at most `step`, edges included) on the six faces of the box [lo, hi],
// each with its outward normal.
void add_box(std::vector<Sample>& samples, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
             double step) {
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int nu = static_cast<int>(std::ceil((hi[u] - lo[u]) / step - 1e-9)) + 1;
    const int nv = static_cast<int>(std::ceil((hi[v] - lo[v]) / step - 1e-9)) + 1;
    for (int side = 0; side < 2; ++side) {
      Eigen::RowVector3f normal = Eigen::RowVector3f::Zero();
      normal[axis] = side == 0 ? -1.0f : 1.0f;
      for (int i = 0; i < nu; ++i) {
        for (int j = 0; j < nv; ++j) {
          Eigen::Vector3d p;
          p[axis] = side == 0 ? lo[axis] : hi[axis];
          p[u] = lo[u] + (hi[u] - lo[u]) * i / (nu - 1);
          p[v] = lo[v] + (hi[v] - lo[v]) * j / (nv - 1);
          samples.push_back({p.cast<float>().transpose(), normal});
        }
      }
    }
  }
}

// Seat top at y = 0 (the seat height), back rising to y = 0.5 (p_max) behind it at x < -0.2,
// legs from the floor at y = -0.5 to the seat underside at y = -0.05.
std::vector<Sample> chair_back_and_legs() {
  std::vector<Sample> samples;
  add_box(samples, {-0.25, 0.0, -0.25}, {-0.2, 0.5, 0.25}, 0.05);  // back
  for (double x : {-0.25, 0.2}) {
    for (double z : {-0.25, 0.2}) add_box(samples, {x, -0.5, z}, {x + 0.05, -0.05, z + 0.05}, 0.05);
  }
  return samples;
}

std::vector<Sample> synthetic_chair() {
  std::vector<Sample> samples = chair_back_and_legs();
  add_box(samples, {-0.25, -0.05, -0.25}, {0.25, 0.0, 0.25}, 0.05);  // seat slab
  return samples;
}

enum Chart { kA = 0, kB = 1, kC = 2, kD = 3 };

// A probe point appended to the chair, with its expected chart and UV target.
struct Probe {
  const char* what;
  Sample sample;
  Chart chart;
  Eigen::Vector2d uv;
};

Probe probe(const char* what, const Eigen::RowVector3f& p, const Eigen::RowVector3f& n, Chart chart,
            double u, double v) {
  return {what, {p, n}, chart, {u, v}};
}

// With p_seat = 0 and p_max = 0.5: p_y' = p_y - 0.55, m' = (p_x, p_y', p_z) . n < 0,
// m'' = p_y > -0.2, t = (p_x, p_z) d with d^2 = (r^2 + 4 p_y^2) / r^2, r^2 = p_x^2 + p_z^2.
std::vector<Probe> probes() {
  const float band = -0.2f;  // 0 - 0.2f: the band's lower bound, itself outside (strict ">")
  const float tiny = std::numeric_limits<float>::denorm_min();
  const Eigen::RowVector3f up = v3(0, 1, 0), down = v3(0, -1, 0);
  const Eigen::RowVector3f front = v3(1, 0, 0), rear = v3(-1, 0, 0);
  using std::sqrt;
  return {
      // dot -0.55, d = 1
      probe("seat top", v3(0.05f, 0.0f, 0.0f), up, kA, 0.05, 0.0),
      // dot -0.2, d^2 = 0.3 / 0.05
      probe("front of the back", v3(-0.2f, 0.25f, 0.1f), front, kA, -0.2 * sqrt(6.0),
            0.1 * sqrt(6.0)),
      // dot 0.25, d^2 = 0.3225 / 0.0725
      probe("rear of the back", v3(-0.25f, 0.25f, 0.1f), rear, kB, -0.25 * sqrt(0.3225 / 0.0725),
            0.1 * sqrt(0.3225 / 0.0725)),
      // dot -0.05, |t| = sqrt(0.050625 + 1) = 1.025
      probe("top of the back", v3(-0.225f, 0.5f, 0.0f), up, kA, -1.025, 0.0),
      // dot 0.6, in the band, d^2 = 0.03 / 0.02
      probe("seat underside", v3(0.1f, -0.05f, 0.1f), down, kB, 0.1 * sqrt(1.5), 0.1 * sqrt(1.5)),
      // dot -0.2, below the band, d^2 = 0.44 / 0.08
      probe("inner side of a leg", v3(0.2f, -0.3f, 0.2f), rear, kC, 0.2 * sqrt(5.5),
            0.2 * sqrt(5.5)),
      // dot 0.25, d^2 = 0.473125 / 0.113125
      probe("outer side of a leg", v3(0.25f, -0.3f, 0.225f), front, kD,
            0.25 * sqrt(0.473125 / 0.113125), 0.225 * sqrt(0.473125 / 0.113125)),
      // dot 1.05, d^2 = 1.10125 / 0.10125
      probe("foot of a leg", v3(0.225f, -0.5f, 0.225f), down, kD, 0.225 * sqrt(1.10125 / 0.10125),
            0.225 * sqrt(1.10125 / 0.10125)),
      // dot -0.2, d^2 = 0.730625 / 0.090625
      probe("leg facing the axis in z", v3(0.225f, -0.4f, 0.2f), v3(0, 0, -1), kC,
            0.225 * sqrt(0.730625 / 0.090625), 0.2 * sqrt(0.730625 / 0.090625)),
      // dot -0.2, d^2 = 0.250625 / 0.090625 for both
      probe("on the band's lower bound", v3(0.2f, band, 0.225f), rear, kC,
            0.2 * sqrt(0.250625 / 0.090625), 0.225 * sqrt(0.250625 / 0.090625)),
      probe("just inside the band", v3(0.2f, std::nextafter(band, 0.0f), 0.225f), rear, kA,
            0.2 * sqrt(0.250625 / 0.090625), 0.225 * sqrt(0.250625 / 0.090625)),
      // dot exactly 0: m' = 0; |t| = hypot(0.1, 0.2)
      probe("grazing", v3(0.0f, -0.1f, 0.1f), front, kB, 0.0, sqrt(0.05)),
      // on the vertical axis: (0, 0)
      probe("on the axis below the seat", v3(0.0f, -0.3f, 0.0f), down, kD, 0.0, 0.0),
      probe("on the axis at seat height", v3(0.0f, 0.0f, 0.0f), up, kA, 0.0, 0.0),
      // next to the axis: the direction of (p_x, p_z) at length sqrt(r^2 + 4 dy^2), no overflow
      probe("1e-30 off the axis", v3(1e-30f, -0.3f, 0.0f), down, kD, 0.6, 0.0),
      probe("a denormal off the axis", v3(-tiny, 0.1f, tiny), up, kA, -0.2 / sqrt(2.0),
            0.2 / sqrt(2.0)),
  };
}

struct ChairWithProbes {
  PointCloud cloud;
  std::vector<Probe> probes;
  Eigen::Index first_probe = 0;
};

ChairWithProbes chair_with_probes() {
  ChairWithProbes chair;
  std::vector<Sample> samples = synthetic_chair();
  chair.first_probe = static_cast<Eigen::Index>(samples.size());
  chair.probes = probes();
  for (const Probe& probe : chair.probes) samples.push_back(probe.sample);
  chair.cloud = cloud_of(samples);
  return chair;
}

PriorTargets chair_targets(const PointCloud& cloud) {
  return find_prior("shapenet-chairs").compute(cloud, "chair-0042");
}

TEST(PriorChairs, SeatHeightIsTheTopOfTheSeatColumn) {
  const SeatHeight seat = chair_seat_height(cloud_of(synthetic_chair()), "chair-0042");
  EXPECT_EQ(seat.y, 0.0f);
  EXPECT_EQ(seat.widen, 1.0f);
  EXPECT_TRUE(chair_targets(cloud_of(synthetic_chair())).note.empty());
}

TEST(PriorChairs, SeatColumnBoundsAreStrict) {
  std::vector<Sample> samples = synthetic_chair();
  const Eigen::RowVector3f up = v3(0, 1, 0);
  // Higher points just outside the column, one per bound: the seat height stays 0.
  samples.push_back({v3(0.1f, 0.04f, 0.0f), up});
  samples.push_back({v3(0.0f, 0.045f, 0.0f), up});
  samples.push_back({v3(0.05f, 0.03f, 0.05f), up});
  samples.push_back({v3(0.05f, 0.03f, -0.05f), up});
  EXPECT_EQ(chair_seat_height(cloud_of(samples), "chair-0042").y, 0.0f);
  // A cushion point just inside the corner of the column raises it.
  samples.push_back({v3(std::nextafter(0.1f, 0.0f), 0.02f, std::nextafter(-0.05f, 0.0f)), up});
  EXPECT_EQ(chair_seat_height(cloud_of(samples), "chair-0042").y, 0.02f);
}

TEST(PriorChairs, SeatHeightMovesTheBandAndTheTarget) {
  std::vector<Sample> samples = synthetic_chair();
  samples.push_back({v3(0.05f, 0.0625f, 0.0f), v3(0, 1, 0)});  // cushion: p_seat = 0.0625
  const Eigen::Index leg = static_cast<Eigen::Index>(samples.size());
  samples.push_back({v3(0.2f, -0.15f, 0.2f), v3(-1, 0, 0)});   // in the band: -0.15 > -0.1375? no
  samples.push_back({v3(0.2f, -0.125f, 0.2f), v3(-1, 0, 0)});  // -0.125 > -0.1375: yes
  const PriorTargets targets = chair_targets(cloud_of(samples));
  EXPECT_EQ(targets.masks(leg, kC), 1.0f);
  EXPECT_EQ(targets.masks(leg + 1, kA), 1.0f);
  // At seat height d = 1: the target is (p_x, p_z) itself.
  EXPECT_NEAR(targets.uv(leg - 1, 0), 0.05, 1e-7);
  EXPECT_EQ(targets.uv(leg - 1, 1), 0.0f);
  // The leg point at 0.1875 below the seat: d^2 = (0.08 + 4 * 0.1875^2) / 0.08.
  EXPECT_NEAR(targets.uv(leg + 1, 0), 0.2 * std::sqrt(0.220625 / 0.08), 1e-6);
}

TEST(PriorChairs, ChosenPointsGetTheirQuadrantAndTarget) {
  const ChairWithProbes chair = chair_with_probes();
  const PriorTargets targets = chair_targets(chair.cloud);
  ASSERT_EQ(targets.masks.cols(), 4);
  for (size_t k = 0; k < chair.probes.size(); ++k) {
    const Probe& probe = chair.probes[k];
    const Eigen::Index i = chair.first_probe + static_cast<Eigen::Index>(k);
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(targets.masks(i, c), c == probe.chart ? 1.0f : 0.0f)
          << probe.what << ": chart " << c;
    }
    EXPECT_NEAR(targets.uv(i, 0), probe.uv.x(), 1e-6) << probe.what;
    EXPECT_NEAR(targets.uv(i, 1), probe.uv.y(), 1e-6) << probe.what;
  }
}

TEST(PriorChairs, EveryQuadrantIsUsedAndNothingIsNaN) {
  const ChairWithProbes chair = chair_with_probes();
  const PriorTargets targets = chair_targets(chair.cloud);
  ASSERT_EQ(targets.masks.rows(), chair.cloud.size());
  ASSERT_EQ(targets.uv.rows(), chair.cloud.size());
  EXPECT_TRUE(targets.masks.allFinite());
  EXPECT_TRUE(targets.uv.allFinite());
  for (Eigen::Index i = 0; i < targets.masks.rows(); ++i) {
    EXPECT_EQ(targets.masks.row(i).sum(), 1.0f) << "row " << i;
  }
  for (int c = 0; c < 4; ++c) EXPECT_GT(targets.masks.col(c).sum(), 0.0f) << "chart " << c;
}

// A ring seat: the slab of synthetic_chair with a square hole around the seat column.
std::vector<Sample> ring_seat_chair() {
  std::vector<Sample> samples = chair_back_and_legs();
  add_box(samples, {-0.25, -0.05, -0.25}, {-0.1, 0.0, 0.25}, 0.05);  // behind the hole
  add_box(samples, {0.15, -0.05, -0.25}, {0.25, 0.0, 0.25}, 0.05);   // in front of it
  add_box(samples, {-0.1, -0.05, -0.25}, {0.15, 0.0, -0.1}, 0.05);   // beside it, right
  add_box(samples, {-0.1, -0.05, 0.1}, {0.15, 0.0, 0.25}, 0.05);     // beside it, left
  return samples;
}

TEST(PriorChairs, AHoleInTheSeatTakesTheSeatFromItsRim) {
  // The paper's column (0 < x < 0.1, |z| < 0.05) is empty; grown 4 times it reaches the rim at
  // |z| = 0.1 (strictly inside |z| < 0.2) and x = -0.1, 0.15, whose top is the seat, y = 0.
  const PointCloud cloud = cloud_of(ring_seat_chair());
  const SeatHeight seat = chair_seat_height(cloud, "ring-seat");
  EXPECT_EQ(seat.y, 0.0f);
  EXPECT_EQ(seat.widen, 4.0f);
  const PriorTargets targets = find_prior("shapenet-chairs").compute(cloud, "ring-seat");
  EXPECT_NE(targets.note.find("grown 4 times"), std::string::npos) << targets.note;
  // The same targets as the whole slab gives wherever the points are the same: the band is the
  // seat's, not the back's top.
  const PriorTargets whole = chair_targets(cloud_of(synthetic_chair()));
  const Eigen::Index shared = static_cast<Eigen::Index>(chair_back_and_legs().size());
  EXPECT_EQ(targets.masks.topRows(shared), whole.masks.topRows(shared));
  EXPECT_EQ(targets.uv.topRows(shared), whole.uv.topRows(shared));
}

TEST(PriorChairs, NoSeatAtAllStillGivesTargetsAndSaysSo) {
  // Back and legs only (a frame without its slab): the column grown 8 times meets the back first,
  // whose top is then the seat height, so the upper band is the back's top 0.2 and the rest lies
  // below it. Training goes on; the note is the shape's warning in auv-preprocess.
  const PointCloud cloud = cloud_of(chair_back_and_legs());
  const PriorTargets targets = chair_targets(cloud);
  EXPECT_EQ(chair_seat_height(cloud, "chair-0042").y, 0.5f);
  EXPECT_EQ(chair_seat_height(cloud, "chair-0042").widen, 8.0f);
  EXPECT_NE(targets.note.find("grown 8 times"), std::string::npos) << targets.note;
  EXPECT_TRUE(targets.uv.allFinite());
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const bool upper = targets.masks(i, kA) + targets.masks(i, kB) > 0;
    EXPECT_EQ(upper, cloud.points(i, 1) > 0.5f - 0.2f) << "point " << i;
  }
}

TEST(PriorChairs, NoPointsThrowsNamingTheShape) {
  try {
    chair_targets(PointCloud{});
    ADD_FAILURE() << "expected GeometryError";
  } catch (const GeometryError& error) {
    EXPECT_NE(std::string(error.what()).find("chair-0042"), std::string::npos) << error.what();
  }
}

TEST(PriorChairs, OtherPointsGetTheTargetsOfTheShapesOwnSeatAndTop) {
  // Points queried apart from the shape (a mesh's face centres in auv-eval) take the seat height
  // and top of the shape's points: the same targets as if they were among them. Alone, these two
  // would put the seat at their own column point, y = -0.3, and the leg point in the upper band.
  const PointCloud shape = cloud_of(synthetic_chair());
  const std::vector<Sample> probe_samples = {{v3(0.2f, -0.3f, 0.2f), v3(-1, 0, 0)},    // a leg, below the band
                                             {v3(0.05f, -0.3f, 0.0f), v3(0, -1, 0)}};  // under the seat
  const PointCloud probes = cloud_of(probe_samples);
  const Prior& prior = find_prior("shapenet-chairs");
  const PriorTargets at = prior.targets_at(shape, probes, "chair-0042");
  std::vector<Sample> with = synthetic_chair();
  with.insert(with.end(), probe_samples.begin(), probe_samples.end());
  const PriorTargets together = prior.compute(cloud_of(with), "chair-0042");
  EXPECT_EQ(at.masks, together.masks.bottomRows(2));
  EXPECT_EQ(at.uv, together.uv.bottomRows(2));
  EXPECT_EQ(at.masks(0, kC), 1.0f);
  EXPECT_EQ(prior.compute(probes, "chair-0042").masks(0, kA), 1.0f);
}

}  // namespace
}  // namespace auvnet::geometry
