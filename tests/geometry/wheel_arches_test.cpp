// The wheel arches found in a car's side view (wheel_arches.h), and the cars-wheels prior that
// moves them to a typical car's places.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "auvnet/geometry/frame.h"
#include "auvnet/geometry/import.h"
#include "auvnet/geometry/prior.h"
#include "auvnet/geometry/sample.h"
#include "test_meshes.h"
#include "wheel_arches.h"

namespace auvnet::geometry {
namespace {

using test::cloud_of;
using test::Sample;
using test::v3;

constexpr float kLength = 1.0f, kHeight = 0.26f, kHalfWidth = 0.2f;
constexpr float kArchRadius = 0.08f, kArchCentreY = -0.1f;  // 0.03 above the box's floor

// A box car (x in [-0.5, 0.5], y in [-0.13, 0.13], z in [-0.2, 0.2]) on a grid of points; with
// arches, its sides have half-disc bites centred at rear_x and front_x, through which the wheel
// wells (walls at |z| = 0.1, half the half width) show; the floor stops at the wells.
std::vector<Sample> box_car(bool arches, float rear_x = -0.3f, float front_x = 0.32f) {
  std::vector<Sample> samples;
  const float step = 0.004f;
  auto in_arch = [&](float x, float y) {
    for (float c : {rear_x, front_x})
      if (arches && std::hypot(x - c, y - kArchCentreY) < kArchRadius) return true;
    return false;
  };
  const float well = 0.5f * kHalfWidth;
  for (float x = -kLength / 2; x <= kLength / 2; x += step)
    for (float y = -kHeight / 2; y <= kHeight / 2; y += step)
      for (float side : {-1.0f, 1.0f}) {
        const float z = in_arch(x, y) ? well : kHalfWidth;  // skin, or the well behind it
        samples.push_back({v3(x, y, side * z), v3(0, 0, side)});
      }
  for (float x = -kLength / 2; x <= kLength / 2; x += step)
    for (float z = -kHalfWidth; z <= kHalfWidth; z += step) {
      samples.push_back({v3(x, kHeight / 2, z), v3(0, 1, 0)});
      if (std::abs(z) < well || !in_arch(x, -kHeight / 2)) samples.push_back({v3(x, -kHeight / 2, z), v3(0, -1, 0)});
    }
  return samples;
}

TEST(WheelArches, FoundWhereTheBitesAre) {
  const auto found = find_wheel_arches(cloud_of(box_car(true)));
  ASSERT_TRUE(found.has_value());
  // Box-scaled: x / 0.5, y / 0.13. One slice of the side-view grid is 0.01 of the box.
  EXPECT_NEAR(found->rear_x, -0.3f / 0.5f, 0.02f);
  EXPECT_NEAR(found->front_x, 0.32f / 0.5f, 0.02f);
  EXPECT_NEAR(found->centre_y, kArchCentreY / (kHeight / 2), 0.12f);  // a tenth of the height: the circle fit
}

TEST(WheelArches, NoneOnACarWithoutThem) {
  EXPECT_FALSE(find_wheel_arches(cloud_of(box_car(false))).has_value());
  EXPECT_FALSE(find_wheel_arches(PointCloud{}).has_value());
}

TEST(WheelArches, NoneWhenTheArchesDifferTooMuch) {
  // The rear "arch" runs into the front one's half: one wide bite and one normal one.
  std::vector<Sample> samples = box_car(true);
  for (Sample& s : samples)
    if (s.p.x() > -0.45f && s.p.x() < -0.05f && s.p.y() < kArchCentreY && std::abs(s.p.z()) > 0.15f) s.p.z() *= 0.5f;
  EXPECT_FALSE(find_wheel_arches(cloud_of(samples)).has_value());
}

TEST(WheelArches, TheWheelsPriorPutsThemInATypicalCarsPlace) {
  // Two cars whose wheels sit at different places: on the side view (no depth) the u of a door
  // point straight above each car's rear wheel is the same, a typical car's, while cars-sides
  // keeps each car's own.
  std::vector<float> wheels_u, sides_u;
  for (float rear : {-0.3f, -0.22f}) {
    std::vector<Sample> samples = box_car(true, rear, 0.3f);
    samples.push_back({v3(rear, 0.05f, kHalfWidth), v3(0, 0, 1)});
    const PointCloud cloud = cloud_of(samples);
    const Eigen::Index door = cloud.size() - 1;
    wheels_u.push_back(find_prior("cars-wheels").compute(cloud, "box-car").uv(door, 0));
    sides_u.push_back(find_prior("cars-sides").compute(cloud, "box-car").uv(door, 0));
  }
  EXPECT_NEAR(wheels_u[0], wheels_u[1], 0.006f);
  EXPECT_GT(std::abs(sides_u[0] - sides_u[1]), 0.03f);
}

TEST(WheelArches, WithoutArchesTheWheelsPriorIsTheSidesPrior) {
  const PointCloud cloud = cloud_of(box_car(false));
  const PriorTargets wheels = find_prior("cars-wheels").compute(cloud, "box-car");
  const PriorTargets sides = find_prior("cars-sides").compute(cloud, "box-car");
  EXPECT_TRUE(wheels.uv.isApprox(sides.uv));
  EXPECT_TRUE(wheels.masks.isApprox(sides.masks));
}

// The bundled game cars: where arches are found, they are where parts.json's wheel centres are.
TEST(WheelArches, FoundOnTheSampleCarsWhereTheirWheelsAre) {
  const std::filesystem::path cars = std::filesystem::path(AUVNET_SAMPLE_DATA_DIR) / "cars";
  const Frame source = make_frame("+z", "+y"), target = make_frame("+y", "+x");
  int found = 0;
  for (const char* name : {"ATT", "G-P34", "GTV6", "M8", "TL"}) {
    Mesh mesh = load_mesh(cars / name / "model.obj");
    const Eigen::Matrix4d transform = unit_cube_transform(mesh, source, target);
    transform_mesh(mesh, transform);
    const PointCloud cloud = sample_surface(mesh, 40000, 0);
    const auto arches = find_wheel_arches(cloud);
    if (!arches) continue;
    ++found;
    const nlohmann::json parts = nlohmann::json::parse(std::ifstream(cars / name / "parts.json"));
    const Eigen::RowVector3f lo = cloud.points.colwise().minCoeff(), hi = cloud.points.colwise().maxCoeff();
    double rear = 0, front = 0;
    for (const auto& c : parts["wheel_centres"]) {
      const Eigen::Vector4d p = transform * Eigen::Vector4d(c[0], c[1], c[2], 1.0);
      const double scaled = 2.0 * (p.x() - lo.x()) / (hi.x() - lo.x()) - 1.0;
      (scaled < 0 ? rear : front) += scaled / 2;  // two wheels per axle
    }
    EXPECT_NEAR(arches->rear_x, rear, 0.04) << name;  // 2 % of the car's length
    EXPECT_NEAR(arches->front_x, front, 0.04) << name;
  }
  EXPECT_GE(found, 2);
}

}  // namespace
}  // namespace auvnet::geometry
