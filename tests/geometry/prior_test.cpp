// The two-chart priors (supplementary Sec. 2.1-2.5, vdrift-cars) and the prior registry, on small
// hand-made point sets: normals and positions on both sides of every threshold and exactly on it.
#include "auvnet/geometry/prior.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "auvnet/geometry/error.h"
#include "test_meshes.h"

namespace auvnet::geometry {
namespace {

using test::cloud_of;
using test::Sample;
using test::v3;

PriorTargets compute(const std::string& prior, const std::vector<Sample>& samples) {
  return find_prior(prior).compute(cloud_of(samples), "test-shape");
}

// Checks masks column 0 against `front` (1 = front chart) and column 1 against its complement.
void expect_front(const PriorTargets& targets, const std::vector<int>& front) {
  ASSERT_EQ(targets.masks.rows(), static_cast<Eigen::Index>(front.size()));
  ASSERT_EQ(targets.masks.cols(), 2);
  for (size_t i = 0; i < front.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    EXPECT_EQ(targets.masks(row, 0), static_cast<float>(front[i])) << "point " << i;
    EXPECT_EQ(targets.masks(row, 1), static_cast<float>(1 - front[i])) << "point " << i;
  }
}

// Checks the UV target is exactly the point coordinates (u_axis, v_axis).
void expect_uv_axes(const PriorTargets& targets, const std::vector<Sample>& samples, int u_axis,
                    int v_axis) {
  ASSERT_EQ(targets.uv.rows(), static_cast<Eigen::Index>(samples.size()));
  for (size_t i = 0; i < samples.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    EXPECT_EQ(targets.uv(row, 0), samples[i].p[u_axis]) << "point " << i;
    EXPECT_EQ(targets.uv(row, 1), samples[i].p[v_axis]) << "point " << i;
  }
}

// The next float after `value` towards `direction`.
float next(float value, float direction) { return std::nextafter(value, direction); }

const Eigen::RowVector3f kOrigin = v3(0.0f, 0.0f, 0.0f);
const std::vector<Sample> kUvPoints = {{v3(0.1f, -0.2f, 0.3f), v3(0.0f, 0.0f, 1.0f)},
                                       {v3(-0.5f, 0.5f, -0.25f), v3(0.0f, 0.0f, -1.0f)},
                                       {v3(0.375f, 0.0f, -0.125f), v3(1.0f, 0.0f, 0.0f)}};

TEST(PriorHeads, FrontWhenNormalZAboveMinusHalf) {
  const std::vector<Sample> samples = {
      {kOrigin, v3(0.0f, 0.0f, 1.0f)},                       // face front
      {kOrigin, v3(0.0f, 0.0f, -1.0f)},                      // back of the head
      {kOrigin, v3(1.0f, 0.0f, 0.0f)},                       // side: 90 degrees from +z
      {kOrigin, v3(0.0f, -1.0f, 0.0f)},                      // under the chin
      {kOrigin, v3(0.0f, 0.8660254f, -0.5f)},                // exactly 120 degrees: strict ">"
      {kOrigin, v3(0.0f, 0.8660254f, next(-0.5f, 0.0f))},    // just inside
      {kOrigin, v3(0.0f, 0.8660254f, next(-0.5f, -1.0f))}};  // just outside
  expect_front(compute("triplegangers-heads", samples), {1, 0, 1, 1, 0, 1, 0});
}

TEST(PriorHeads, MaskIgnoresPosition) {
  const std::vector<Sample> samples = {{v3(0.4f, 0.4f, -0.4f), v3(0.0f, 0.0f, 1.0f)},
                                       {v3(-0.4f, -0.4f, 0.4f), v3(0.0f, 0.0f, -1.0f)}};
  expect_front(compute("triplegangers-heads", samples), {1, 0});
}

TEST(PriorHeads, UvIsXy) {
  expect_uv_axes(compute("triplegangers-heads", kUvPoints), kUvPoints, 0, 1);
}

// Reading: n . (0, 1, 1) / sqrt(2) > -0.5, i.e. n_y + n_z > -sqrt(2) / 2 (docs/priors.md).
TEST(PriorBodies, FrontWhenNormalWithin120DegreesOfYzDiagonal) {
  const float h = 0.70710678f;  // float(sqrt(2) / 2), the rule's threshold
  const std::vector<Sample> samples = {
      {kOrigin, v3(0.0f, 0.0f, 1.0f)},   // chest
      {kOrigin, v3(0.0f, 0.0f, -1.0f)},  // back: -0.707
      {kOrigin, v3(0.0f, 1.0f, 0.0f)},   // top of the head
      {kOrigin, v3(0.0f, -1.0f, 0.0f)},  // sole of a foot: back chart (n_z > -0.5 would say front)
      {kOrigin, v3(1.0f, 0.0f, 0.0f)},   // side of the torso: 0
      {kOrigin, v3(-1.0f, 0.0f, 0.0f)},  // other side
      {kOrigin, v3(0.0f, 0.5f, -0.8660254f)},   // top of the shoulder blades: -0.366, front
                                                // (a renormalised yz projection would say back)
      {kOrigin, v3(0.0f, -0.6f, -0.8f)},        // underside of the buttocks: -1.4
      {kOrigin, v3(h, 0.0f, -h)},               // exactly 120 degrees: strict ">"
      {kOrigin, v3(h, 0.0f, next(-h, 0.0f))},   // just inside
      {kOrigin, v3(h, 0.0f, next(-h, -1.0f))},  // just outside
      {kOrigin, v3(h, -h, 0.0f)}};              // exactly 120 degrees through y
  expect_front(compute("renderpeople-bodies", samples), {1, 0, 1, 0, 1, 1, 1, 0, 0, 1, 0, 0});
}

TEST(PriorBodies, UvIsXy) {
  expect_uv_axes(compute("renderpeople-bodies", kUvPoints), kUvPoints, 0, 1);
}

TEST(PriorAnimals, FrontWhenNormalXPositive) {
  const std::vector<Sample> samples = {
      {kOrigin, v3(1.0f, 0.0f, 0.0f)},    // +x flank
      {kOrigin, v3(-1.0f, 0.0f, 0.0f)},   // -x flank
      {kOrigin, v3(0.0f, 0.0f, 1.0f)},    // n_x exactly 0: strict ">"
      {kOrigin, v3(-0.0f, 1.0f, 0.0f)},   // negative zero is zero
      {kOrigin, v3(1e-6f, 0.0f, -1.0f)},  // just +x
      {kOrigin, v3(-1e-6f, 0.0f, 1.0f)},  // just -x
      {kOrigin, v3(std::numeric_limits<float>::denorm_min(), 1.0f, 0.0f)}};  // smallest +x
  expect_front(compute("turbosquid-animals", samples), {1, 0, 0, 0, 1, 0, 1});
}

TEST(PriorAnimals, UvIsYz) {
  expect_uv_axes(compute("turbosquid-animals", kUvPoints), kUvPoints, 1, 2);
}

TEST(PriorTurbosquidCars, FrontUnlessFacingDown) {
  const std::vector<Sample> samples = {
      {kOrigin, v3(0.0f, -1.0f, 0.0f)},                     // underbody
      {kOrigin, v3(0.0f, 1.0f, 0.0f)},                      // roof
      {kOrigin, v3(1.0f, 0.0f, 0.0f)},                      // door
      {kOrigin, v3(0.0f, 0.0f, -1.0f)},                     // nose (cars face -z)
      {kOrigin, v3(0.8660254f, -0.5f, 0.0f)},               // exactly 60 degrees below: strict ">"
      {kOrigin, v3(0.8660254f, next(-0.5f, 0.0f), 0.0f)},   // just above
      {kOrigin, v3(0.8660254f, next(-0.5f, -1.0f), 0.0f)},  // just below
      {v3(0.0f, 0.4f, 0.0f), v3(0.0f, -1.0f, 0.0f)}};       // high but facing down: no height rule
  expect_front(compute("turbosquid-cars", samples), {0, 1, 1, 1, 0, 1, 0, 0});
}

TEST(PriorTurbosquidCars, UvIsXz) {
  expect_uv_axes(compute("turbosquid-cars", kUvPoints), kUvPoints, 0, 2);
}

// The cases shared by shapenet-cars and vdrift-cars (same rule).
const std::vector<Sample> kShapenetCarCases = {
    {v3(0.0f, 0.1f, 0.0f), v3(0.0f, -1.0f, 0.0f)},   // upper half facing down: front by height
    {v3(0.0f, 0.0f, 0.0f), v3(0.0f, -1.0f, 0.0f)},   // p_y exactly 0: strict ">"
    {v3(0.0f, -0.0f, 0.0f), v3(0.0f, -1.0f, 0.0f)},  // negative zero is zero
    {v3(0.0f, std::numeric_limits<float>::denorm_min(), 0.0f), v3(0.0f, -1.0f, 0.0f)},
    {v3(0.0f, -0.1f, 0.0f), v3(0.0f, -1.0f, 0.0f)},                    // underbody
    {v3(0.0f, -0.1f, 0.0f), v3(0.0f, 1.0f, 0.0f)},                     // lower half facing up
    {v3(0.0f, -0.1f, 0.0f), v3(0.8660254f, -0.5f, 0.0f)},              // n_y exactly -0.5
    {v3(0.0f, -0.1f, 0.0f), v3(0.8660254f, next(-0.5f, 0.0f), 0.0f)},  // just above
    {v3(0.0f, 0.0f, 0.2f), v3(0.0f, 0.0f, 1.0f)}};                     // door at mid height
const std::vector<int> kShapenetCarFront = {1, 0, 0, 1, 0, 1, 0, 1, 1};

TEST(PriorShapenetCars, FrontIfUpperHalfOrNotFacingDown) {
  expect_front(compute("shapenet-cars", kShapenetCarCases), kShapenetCarFront);
}

TEST(PriorShapenetCars, UvIsXz) {
  expect_uv_axes(compute("shapenet-cars", kUvPoints), kUvPoints, 0, 2);
}

TEST(PriorVdriftCars, SameThresholdsAsShapenetCars) {
  expect_front(compute("vdrift-cars", kShapenetCarCases), kShapenetCarFront);
}

// Surfaces of a VDrift body in the ShapeNet-car frame (front +x, up +y, unit cube).
TEST(PriorVdriftCars, GameCarSurfaces) {
  const std::vector<Sample> samples = {
      {v3(-0.05f, 0.13f, 0.0f), v3(0.0f, 1.0f, 0.0f)},      // roof
      {v3(0.05f, 0.12f, 0.0f), v3(0.0f, -0.9f, -0.4359f)},  // inner layer of double-sided glass
      {v3(0.1f, -0.12f, 0.05f), v3(0.0f, -1.0f, 0.0f)},     // underbody
      {v3(0.3f, -0.01f, 0.2f), v3(0.0f, -1.0f, 0.0f)},      // open wheel arch ceiling, low half
      {v3(0.3f, 0.01f, 0.2f), v3(0.0f, -1.0f, 0.0f)},       // arch ceiling of a low sports car
      {v3(0.3f, -0.02f, 0.2f), v3(0.0f, 0.0f, 1.0f)},       // arch side wall
      {v3(0.0f, -0.05f, 0.21f), v3(0.0f, 0.0f, 1.0f)},      // door
      {v3(0.0f, -0.1f, 0.2f), v3(0.0f, -0.6f, 0.8f)}};      // sill underside, 53 degrees off -y
  const PriorTargets targets = compute("vdrift-cars", samples);
  expect_front(targets, {1, 1, 0, 0, 1, 1, 1, 0});
  expect_uv_axes(targets, samples, 0, 2);
}

const std::vector<std::string> kNames = {
    "triplegangers-heads", "renderpeople-bodies", "turbosquid-animals", "turbosquid-cars",
    "shapenet-cars",       "shapenet-chairs",     "vdrift-cars",         "cars-sides"};

TEST(PriorRegistry, TableHoldsEveryDatasetInAFixedOrder) {
  std::vector<std::string> names;
  for (const Prior& prior : prior_table()) names.push_back(prior.name);
  EXPECT_EQ(names, kNames);
}

TEST(PriorRegistry, EveryNameIsFoundAndComplete) {
  for (const std::string& name : kNames) {
    const Prior& prior = find_prior(name);
    EXPECT_EQ(prior.name, name);
    EXPECT_EQ(prior.charts, name == "shapenet-chairs" ? 4 : 2) << name;
    EXPECT_FALSE(prior.uv_target.empty()) << name;
    EXPECT_FALSE(prior.description.empty()) << name;
    EXPECT_NE(prior.rule, nullptr) << name;
  }
}

TEST(PriorRegistry, UnknownNameThrowsListingTheKnownNames) {
  try {
    find_prior("shapenet-planes");
    FAIL() << "expected GeometryError";
  } catch (const GeometryError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("shapenet-planes"), std::string::npos) << message;
    for (const std::string& name : kNames) {
      EXPECT_NE(message.find(name), std::string::npos) << name << " missing from: " << message;
    }
  }
}

// Random points in the unit cube with random unit normals, plus one point in the chairs' seat
// column so every prior accepts the cloud.
PointCloud random_cloud(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coordinate(-0.5f, 0.5f);
  std::normal_distribution<float> gaussian;
  PointCloud cloud;
  cloud.points.resize(count + 1, 3);
  cloud.normals.resize(count + 1, 3);
  for (int i = 0; i < count; ++i) {
    cloud.points.row(i) = v3(coordinate(rng), coordinate(rng), coordinate(rng));
    cloud.normals.row(i) = v3(gaussian(rng), gaussian(rng), gaussian(rng)).normalized();
  }
  cloud.points.row(count) = v3(0.05f, 0.0f, 0.0f);
  cloud.normals.row(count) = v3(0.0f, 1.0f, 0.0f);
  return cloud;
}

TEST(PriorRegistry, MasksAreOneHotRowsSumToOneAndTargetsFinite) {
  const PointCloud cloud = random_cloud(2000, 7);
  for (const Prior& prior : prior_table()) {
    const PriorTargets targets = prior.compute(cloud, "random");
    ASSERT_EQ(targets.masks.rows(), cloud.size()) << prior.name;
    ASSERT_EQ(targets.masks.cols(), prior.charts) << prior.name;
    ASSERT_EQ(targets.uv.rows(), cloud.size()) << prior.name;
    EXPECT_TRUE(targets.uv.allFinite()) << prior.name;
    for (Eigen::Index i = 0; i < cloud.size(); ++i) {
      for (int c = 0; c < prior.charts; ++c) {
        EXPECT_TRUE(targets.masks(i, c) == 0.0f || targets.masks(i, c) == 1.0f) << prior.name;
      }
      EXPECT_EQ(targets.masks.row(i).sum(), 1.0f) << prior.name << " row " << i;
    }
    // Every chart is used on a shape with normals in all directions.
    for (int c = 0; c < prior.charts; ++c) {
      EXPECT_GT(targets.masks.col(c).sum(), 0.0f) << prior.name << " chart " << c;
    }
  }
}

TEST(PriorRegistry, EmptyCloudGivesEmptyTwoChartTargets) {
  for (const Prior& prior : prior_table()) {
    if (prior.charts != 2) continue;  // the chairs prior needs a seat (prior_chairs_test.cpp)
    const PriorTargets targets = prior.compute(PointCloud{}, "empty");
    EXPECT_EQ(targets.masks.rows(), 0) << prior.name;
    EXPECT_EQ(targets.masks.cols(), 2) << prior.name;
    EXPECT_EQ(targets.uv.rows(), 0) << prior.name;
  }
}

// Runs `prior` on `cloud` and expects a GeometryError whose message names the shape.
void expect_rejected(const Prior& prior, const PointCloud& cloud, const std::string& why) {
  try {
    prior.compute(cloud, "bad-shape-17");
    ADD_FAILURE() << prior.name << " accepted " << why;
  } catch (const GeometryError& error) {
    EXPECT_NE(std::string(error.what()).find("bad-shape-17"), std::string::npos) << error.what();
  }
}

TEST(PriorRegistry, RejectsBadInputNamingTheShape) {
  for (const Prior& prior : prior_table()) {
    PointCloud missing_normal = random_cloud(10, 3);
    missing_normal.normals.conservativeResize(missing_normal.size() - 1, 3);
    expect_rejected(prior, missing_normal, "a point without a normal");

    PointCloud nan_point = random_cloud(10, 3);
    nan_point.points(4, 1) = std::numeric_limits<float>::quiet_NaN();
    expect_rejected(prior, nan_point, "a NaN position");

    PointCloud infinite_normal = random_cloud(10, 3);
    infinite_normal.normals(2, 0) = std::numeric_limits<float>::infinity();
    expect_rejected(prior, infinite_normal, "an infinite normal");
  }
}

}  // namespace
}  // namespace auvnet::geometry
