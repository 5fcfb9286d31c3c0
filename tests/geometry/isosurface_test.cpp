#include "auvnet/geometry/isosurface.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "auvnet/geometry/error.h"
#include "message_of.h"

namespace geo = auvnet::geometry;
using auvnet::test::message_of;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The field sampled at the voxel centres, [x][y][z] row-major as isosurface reads it.
std::vector<float> sampled(int resolution, const std::function<double(const Eigen::Vector3d&)>& field) {
  std::vector<float> values;
  for (int x = 0; x < resolution; ++x) {
    for (int y = 0; y < resolution; ++y) {
      for (int z = 0; z < resolution; ++z) {
        const Eigen::Vector3d centre = (Eigen::Vector3d(x, y, z).array() + 0.5) / resolution - 0.5;
        values.push_back(static_cast<float>(field(centre)));
      }
    }
  }
  return values;
}

std::function<double(const Eigen::Vector3d&)> ball(const Eigen::Vector3d& centre, double radius) {
  return [=](const Eigen::Vector3d& p) { return radius - (p - centre).norm(); };
}

// Closed and consistently oriented: every directed edge once, and its reverse once. Returns the
// number of undirected edges.
int expect_closed_and_oriented(const geo::Mesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) ++directed[{mesh.F(f, k), mesh.F(f, (k + 1) % 3)}];
  }
  int bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    bad += count != 1 || reverse == directed.end() || reverse->second != 1;
  }
  EXPECT_EQ(bad, 0) << "directed edges used twice, or without their reverse";
  return static_cast<int>(directed.size() / 2);
}

double signed_volume(const geo::Mesh& mesh) {
  double volume = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

int euler_characteristic(const geo::Mesh& mesh) {
  const int edges = expect_closed_and_oriented(mesh);
  return static_cast<int>(mesh.V.rows()) - edges + static_cast<int>(mesh.F.rows());
}

int connected_components(const geo::Mesh& mesh) {
  std::vector<int> parent(static_cast<size_t>(mesh.V.rows()));
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> root = [&](int v) { return parent[v] == v ? v : parent[v] = root(parent[v]); };
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    for (int k = 1; k < 3; ++k) parent[root(mesh.F(f, k))] = root(mesh.F(f, 0));
  }
  std::set<int> roots;
  for (int v = 0; v < mesh.V.rows(); ++v) roots.insert(root(v));
  return static_cast<int>(roots.size());
}

}  // namespace

class IsosurfaceSphere : public testing::TestWithParam<int> {};

TEST_P(IsosurfaceSphere, IsAClosedOutwardSphereNearTheLevelSet) {
  const int resolution = GetParam();
  const double r0 = 0.3;
  const geo::Mesh mesh = geo::isosurface(sampled(resolution, ball(Eigen::Vector3d::Zero(), r0)), resolution, 0.0f);
  ASSERT_GT(mesh.F.rows(), 0);
  EXPECT_NO_THROW(geo::check_mesh(mesh, "sphere"));  // FM and a material, as Mesh's contract asks
  EXPECT_EQ(euler_characteristic(mesh), 2);          // closed, oriented, genus 0
  EXPECT_EQ(connected_components(mesh), 1);
  EXPECT_NEAR(signed_volume(mesh), 4.0 / 3.0 * kPi * r0 * r0 * r0, 0.015 * 4.0 / 3.0 * kPi * r0 * r0 * r0);
  EXPECT_NEAR(geo::face_areas(mesh).sum(), 4.0 * kPi * r0 * r0, 0.01 * 4.0 * kPi * r0 * r0);
  std::set<std::array<double, 3>> positions;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    EXPECT_NEAR(mesh.V.row(v).norm(), r0, 0.5 / resolution) << "vertex " << v;
    positions.insert({mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2)});
  }
  EXPECT_EQ(positions.size(), static_cast<size_t>(mesh.V.rows())) << "vertices not shared between faces";
}

INSTANTIATE_TEST_SUITE_P(Resolutions, IsosurfaceSphere, testing::Values(32, 64));

TEST(Isosurface, PlaneIsInterpolatedAtVoxelCentresAndClosedAtTheBorder) {
  // Inside where x > 0.1: the half-space reaches five of the grid's faces and is closed on them.
  const int resolution = 8;
  const geo::Mesh mesh =
      geo::isosurface(sampled(resolution, [](const Eigen::Vector3d& p) { return p.x(); }), resolution, 0.1f);
  EXPECT_EQ(euler_characteristic(mesh), 2);
  EXPECT_GT(signed_volume(mesh), 0.35);  // 0.4 x 1 x 1 less what the border's edges cut off
  EXPECT_LT(signed_volume(mesh), 0.4 + 1e-9);
  int on_plane = 0;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    const bool on_border = mesh.V.row(v).cwiseAbs().maxCoeff() == 0.5;
    on_plane += std::abs(mesh.V(v, 0) - 0.1) < 1e-6;
    EXPECT_TRUE(on_border || std::abs(mesh.V(v, 0) - 0.1) < 1e-6) << "vertex " << v << ": " << mesh.V.row(v);
    EXPECT_LE(mesh.V.row(v).cwiseAbs().maxCoeff(), 0.5);
  }
  EXPECT_GT(on_plane, resolution * resolution);
}

TEST(Isosurface, AFieldInsideEverywhereGivesTheGridsClosedBoundary) {
  const int resolution = 4;
  const geo::Mesh mesh = geo::isosurface(std::vector<float>(64, 1.0f), resolution, 0.5f);
  EXPECT_EQ(euler_characteristic(mesh), 2);
  EXPECT_GT(signed_volume(mesh), 0.8);
  EXPECT_LE(signed_volume(mesh), 1.0 + 1e-9);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) EXPECT_EQ(mesh.V.row(v).cwiseAbs().maxCoeff(), 0.5) << v;
}

TEST(Isosurface, NoCrossingGivesAnEmptyMesh) {
  for (const float value : {-1.0f, 0.25f}) {  // below the level, and exactly on it (outside)
    const geo::Mesh mesh = geo::isosurface(std::vector<float>(27, value), 3, 0.25f);
    EXPECT_EQ(mesh.V.rows(), 0) << value;
    EXPECT_EQ(mesh.F.rows(), 0) << value;
  }
}

TEST(Isosurface, RefusesBadGridsWithAMessage) {
  EXPECT_NE(message_of<geo::GeometryError>([] { geo::isosurface({1.0f}, 1, 0.0f); }).find("resolution 1"),
            std::string::npos);
  EXPECT_NE(message_of<geo::GeometryError>([] { geo::isosurface(std::vector<float>(26), 3, 0.0f); }).find("26 values"),
            std::string::npos);
  std::vector<float> values(27, 0.0f);
  values[13] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(message_of<geo::GeometryError>([&] { geo::isosurface(values, 3, 0.0f); }).find("value 13 is NaN"),
            std::string::npos);
  values[13] = std::numeric_limits<float>::infinity();
  EXPECT_NE(message_of<geo::GeometryError>([&] { geo::isosurface(values, 3, 0.0f); }).find("value 13"),
            std::string::npos);
  EXPECT_NE(message_of<geo::GeometryError>([] { geo::isosurface(std::vector<float>(27), 3, NAN); }).find("level"),
            std::string::npos);
}

TEST(Isosurface, NoiseGivesTheSameClosedMeshEveryTime) {
  // Random signs everywhere: many small pieces, every tetrahedron case, all of them closed.
  const int resolution = 12;
  std::mt19937 rng(7);
  std::vector<float> values(resolution * resolution * resolution);
  for (float& v : values) v = static_cast<float>(rng() % 1000) / 1000.0f;
  const geo::Mesh first = geo::isosurface(values, resolution, 0.5f);
  const geo::Mesh second = geo::isosurface(values, resolution, 0.5f);
  ASSERT_GT(first.F.rows(), 1000);
  expect_closed_and_oriented(first);
  EXPECT_GT(signed_volume(first), 0.0);
  EXPECT_TRUE(first.V == second.V);
  EXPECT_TRUE(first.F == second.F);
}

TEST(Isosurface, TwoBallsGiveTwoSpheres) {
  const auto left = ball({-0.22, 0.0, 0.0}, 0.15), right = ball({0.22, 0.0, 0.0}, 0.15);
  const geo::Mesh mesh =
      geo::isosurface(sampled(32, [&](const Eigen::Vector3d& p) { return std::max(left(p), right(p)); }), 32, 0.0f);
  EXPECT_EQ(connected_components(mesh), 2);
  EXPECT_EQ(euler_characteristic(mesh), 4);
}

TEST(Isosurface, TorusHasEulerCharacteristicZero) {
  const auto torus = [](const Eigen::Vector3d& p) { return 0.1 - std::hypot(std::hypot(p.x(), p.y()) - 0.25, p.z()); };
  const geo::Mesh mesh = geo::isosurface(sampled(32, torus), 32, 0.0f);
  EXPECT_EQ(connected_components(mesh), 1);
  EXPECT_EQ(euler_characteristic(mesh), 0);
  EXPECT_NEAR(signed_volume(mesh), 2.0 * kPi * kPi * 0.25 * 0.1 * 0.1, 0.05 * 2.0 * kPi * kPi * 0.25 * 0.1 * 0.1);
}
