// The car prior with a chart per side (cars-sides): charts by side, the side views with the rest
// unrolled around them by depth, one continuous target across the two charts, and the per-axis
// box scaling that gives every car the same layout.
#include <gtest/gtest.h>

#include <vector>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/prior.h"
#include "test_meshes.h"

namespace auvnet::geometry {
namespace {

using test::cloud_of;
using test::Sample;
using test::v3;

// A box car 1 long, 0.26 tall, 0.4 wide, centred (its extreme points fix the box).
std::vector<Sample> box_car() {
  return {
      {v3(0.25f, 0.0f, 0.2f), v3(0, 0, 1)},       // 0 left door
      {v3(0.25f, 0.0f, -0.2f), v3(0, 0, -1)},     // 1 right door
      {v3(0.0f, 0.13f, 0.0001f), v3(0, 1, 0)},    // 2 middle of the roof, just left
      {v3(0.0f, 0.13f, -0.0001f), v3(0, 1, 0)},   // 3 middle of the roof, just right
      {v3(0.0f, 0.13f, 0.1f), v3(0, 1, 0)},       // 4 roof, half-way to the left edge
      {v3(0.5f, 0.0f, 0.0001f), v3(1, 0, 0)},     // 5 middle of the nose
      {v3(-0.5f, 0.0f, 0.0f), v3(-1, 0, 0)},      // 6 tail
      {v3(0.0f, -0.13f, 0.05f), v3(0, -1, 0)},    // 7 underside
  };
}

PriorTargets car_targets(const std::vector<Sample>& samples) {
  return find_prior("cars-sides").compute(cloud_of(samples), "box-car");
}

TEST(PriorCars, ChartsBySide) {
  const PriorTargets t = car_targets(box_car());
  ASSERT_EQ(t.masks.cols(), 2);
  const std::vector<int> left = {1, 0, 1, 0, 1, 1, 0, 1};  // the middle plane itself goes right
  for (size_t i = 0; i < left.size(); ++i) {
    EXPECT_EQ(t.masks(static_cast<Eigen::Index>(i), 0), static_cast<float>(left[i])) << "point " << i;
    EXPECT_EQ(t.masks(static_cast<Eigen::Index>(i), 1), static_cast<float>(1 - left[i])) << "point " << i;
  }
}

TEST(PriorCars, SideViewsWithTheRestUnrolledByDepth) {
  const PriorTargets t = car_targets(box_car());
  const float a = 0.5f, b = 0.1315f, c = 0.2145f;  // the typical half extents
  EXPECT_FLOAT_EQ(t.uv(0, 0), 0.5f * a);           // a door: its side view, box-scaled
  EXPECT_FLOAT_EQ(t.uv(0, 1), 0.0f);
  EXPECT_FLOAT_EQ(t.uv(1, 0), 0.5f * a);           // the right door at the same place (mirrored chart)
  EXPECT_NEAR(t.uv(2, 0), 0.0f, 1e-6);             // the roof's middle: above the side view by the half width
  EXPECT_NEAR(t.uv(2, 1), b + c, 1e-3);
  EXPECT_NEAR(t.uv(4, 1), b + 0.5f * c, 1e-6);     // half-way: half as far
  EXPECT_NEAR(t.uv(5, 0), a + c, 1e-3);            // the nose: ahead of the side view
  EXPECT_NEAR(t.uv(5, 1), 0.0f, 1e-6);
  EXPECT_NEAR(t.uv(6, 0), -(a + c), 1e-6);         // the tail: behind it
  EXPECT_NEAR(t.uv(7, 1), -(b + 0.75f * c), 1e-6); // the underside: below it
}

TEST(PriorCars, OneContinuousTargetAcrossTheCharts) {
  // Just left and just right of the middle plane: different charts, the same place in UV.
  const PriorTargets t = car_targets(box_car());
  EXPECT_NE(t.masks(2, 0), t.masks(3, 0));
  EXPECT_NEAR((t.uv.row(2) - t.uv.row(3)).norm(), 0.0f, 1e-3f);
}

TEST(PriorCars, EveryCarIsScaledToOneLayout) {
  // The same car stretched per axis gets the same targets: the layout is the box's, not the size's.
  std::vector<Sample> stretched = box_car();
  for (Sample& s : stretched) s.p = s.p.cwiseProduct(v3(0.9f, 1.5f, 0.6f));
  const PriorTargets a = car_targets(box_car()), b = car_targets(stretched);
  EXPECT_TRUE(a.masks.isApprox(b.masks));
  EXPECT_TRUE(a.uv.isApprox(b.uv, 1e-5f)) << a.uv << "\n\n" << b.uv;
}

TEST(PriorCars, BadInputNamesTheShape) {
  std::vector<Sample> samples = box_car();
  samples[3].n = v3(NAN, 0, 0);
  try {
    car_targets(samples);
    FAIL() << "a NaN normal was accepted";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("box-car"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace auvnet::geometry
