// The four-chart car prior (cars-band-sides): charts by side and normal, the band's arc length
// over the profile, and the per-axis box scaling that gives every car the same layout.
#include <gtest/gtest.h>

#include <vector>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/prior.h"
#include "test_meshes.h"

namespace auvnet::geometry {
namespace {

using test::cloud_of;
using test::Sample;

Eigen::RowVector3f v3(float x, float y, float z) { return Eigen::RowVector3f(x, y, z); }

// A box car 1 long, 0.26 tall, 0.4 wide, centred (its extreme points fix the box).
std::vector<Sample> box_car() {
  return {
      {v3(0.0f, 0.13f, 0.0f), v3(0, 1, 0)},       // 0 roof middle: band
      {v3(0.5f, 0.13f, 0.0f), v3(0, 1, 0)},       // 1 roof's front edge: band
      {v3(0.5f, 0.0f, 0.1f), v3(1, 0, 0)},        // 2 nose, half-way down: band
      {v3(-0.5f, 0.0f, 0.0f), v3(-1, 0, 0)},      // 3 tail, half-way down: band
      {v3(0.25f, 0.0f, 0.2f), v3(0, 0, 1)},       // 4 left door: chart 1
      {v3(0.0f, 0.1f, 0.19f), v3(0, 0, -1)},      // 5 inner skin of the left window: chart 1
      {v3(0.25f, 0.0f, -0.2f), v3(0, 0, -1)},     // 6 right door: chart 2
      {v3(0.1f, -0.13f, 0.05f), v3(0, -1, 0)},    // 7 underside: chart 3
      {v3(0.0f, 0.1f, 0.0f), v3(0, -1, 0)},       // 8 inner skin of the roof (facing down, above the middle): band
  };
}

PriorTargets car_targets(const std::vector<Sample>& samples) {
  return find_prior("cars-band-sides").compute(cloud_of(samples), "box-car");
}

TEST(PriorCars, ChartsBySideAndNormal) {
  const PriorTargets t = car_targets(box_car());
  ASSERT_EQ(t.masks.cols(), 4);
  const std::vector<int> expected = {0, 0, 0, 0, 1, 1, 2, 3, 0};
  for (size_t i = 0; i < expected.size(); ++i) {
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(t.masks(static_cast<Eigen::Index>(i), k), k == expected[i] ? 1.0f : 0.0f) << "point " << i << " chart " << k;
    }
  }
  EXPECT_EQ(find_prior("cars-band-sides").charts, 4);
}

TEST(PriorCars, UvTargetsOnTheTypicalCar) {
  const PriorTargets t = car_targets(box_car());
  const float a = 0.5f, b = 0.1315f, c = 0.2145f;  // the typical half extents
  EXPECT_FLOAT_EQ(t.uv(0, 0), 0.0f);               // roof middle
  EXPECT_FLOAT_EQ(t.uv(1, 0), a);                  // the roof ends where the nose begins
  EXPECT_FLOAT_EQ(t.uv(2, 0), a + b);              // half-way down the nose
  EXPECT_FLOAT_EQ(t.uv(2, 1), -0.5f * c);          // v = -z, box-scaled
  EXPECT_FLOAT_EQ(t.uv(3, 0), -(a + b));           // the tail, on the other end of the band
  EXPECT_FLOAT_EQ(t.uv(4, 0), 0.5f * a);           // left door: (x, y)
  EXPECT_FLOAT_EQ(t.uv(4, 1), 0.0f);
  EXPECT_FLOAT_EQ(t.uv(6, 0), -0.5f * a);          // right door: (-x, y)
  EXPECT_FLOAT_EQ(t.uv(7, 0), 0.2f * a);           // underside: (x, z)
  EXPECT_FLOAT_EQ(t.uv(7, 1), 0.25f * c);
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
