#include "auvnet/geometry/voxelize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "auvnet/geometry/error.h"
#include "message_of.h"

namespace geo = auvnet::geometry;

TEST(Voxelize, MatchesABruteForceCount) {
  const int res = 8;
  geo::PointCloud cloud;
  const int n = 3000;
  cloud.points.resize(n, 3);
  cloud.colors.resize(n, 4);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> coordinate(-0.6f, 0.6f), unit(0.0f, 1.0f);  // some outside: clamped
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) cloud.points(i, k) = coordinate(rng);
    for (int k = 0; k < 4; ++k) cloud.colors(i, k) = unit(rng);
  }
  const geo::VoxelGrid grid = geo::voxelize(cloud, res);
  ASSERT_EQ(grid.values.size(), static_cast<size_t>(res * res * res * 5));
  int occupied = 0;
  for (int x = 0; x < res; ++x) {
    for (int y = 0; y < res; ++y) {
      for (int z = 0; z < res; ++z) {
        // Brute force: every point, by the voxel rule written out again.
        int count = 0;
        Eigen::Vector4d sum = Eigen::Vector4d::Zero();
        for (int i = 0; i < n; ++i) {
          auto cell = [&](int k) { return std::clamp(static_cast<int>(std::floor((cloud.points(i, k) + 0.5) * res)), 0, res - 1); };
          if (cell(0) == x && cell(1) == y && cell(2) == z) {
            ++count;
            sum += cloud.colors.row(i).cast<double>().transpose();
          }
        }
        occupied += count > 0;
        ASSERT_EQ(grid.at(x, y, z, 0), count > 0 ? 1.0f : 0.0f);
        for (int c = 0; c < 4; ++c) {
          ASSERT_NEAR(grid.at(x, y, z, 1 + c), count > 0 ? sum[c] / count : 0.0, 1e-6);
        }
      }
    }
  }
  EXPECT_GT(occupied, res * res * res / 2);
}

TEST(Voxelize, LayoutIsXThenYThenZThenChannel) {
  geo::PointCloud cloud;
  cloud.points.resize(1, 3);
  cloud.points << -0.49f, 0.0f, 0.49f;  // voxel (0, 2, 3) of 4
  cloud.colors.resize(1, 4);
  cloud.colors << 0.25f, 0.5f, 0.75f, 1.0f;
  const geo::VoxelGrid grid = geo::voxelize(cloud, 4);
  const size_t base = ((0 * 4 + 2) * 4 + 3) * 5;
  EXPECT_EQ(grid.values[base], 1.0f);
  EXPECT_EQ(grid.values[base + 3], 0.75f);
  EXPECT_EQ(geo::voxel_of({0.5f, -0.5f, 0.0f}, 4), Eigen::Vector3i(3, 0, 2));
}

namespace {

// An empty grid with the voxels of the box [lo, hi]^3's faces occupied.
geo::VoxelGrid box_shell(int resolution, int lo, int hi) {
  geo::VoxelGrid grid;
  grid.resolution = resolution;
  grid.values.assign(static_cast<size_t>(resolution * resolution * resolution * geo::VoxelGrid::kChannels), 0.0f);
  for (int x = lo; x <= hi; ++x) {
    for (int y = lo; y <= hi; ++y) {
      for (int z = lo; z <= hi; ++z) {
        const bool face = std::min({x, y, z}) == lo || std::max({x, y, z}) == hi;
        if (face) grid.values[((x * resolution + y) * resolution + z) * geo::VoxelGrid::kChannels] = 1.0f;
      }
    }
  }
  return grid;
}

}  // namespace

TEST(SolidOccupancy, FillsTheInsideOfAClosedShell) {
  const int res = 8;
  const std::vector<std::uint8_t> solid = geo::solid_occupancy(box_shell(res, 2, 6));
  ASSERT_EQ(solid.size(), static_cast<size_t>(res * res * res));
  for (int x = 0; x < res; ++x) {
    for (int y = 0; y < res; ++y) {
      for (int z = 0; z < res; ++z) {
        const bool in_box = std::min({x, y, z}) >= 2 && std::max({x, y, z}) <= 6;
        ASSERT_EQ(solid[(x * res + y) * res + z], in_box ? 1 : 0) << x << " " << y << " " << z;
      }
    }
  }
}

TEST(SolidOccupancy, AShellOnTheGridsBorderIsFilledToo) {
  // No empty border voxel to start the outside from: everything is solid.
  const std::vector<std::uint8_t> solid = geo::solid_occupancy(box_shell(6, 0, 5));
  EXPECT_EQ(std::count(solid.begin(), solid.end(), 1), 6 * 6 * 6);
}

TEST(SolidOccupancy, AShellWithAHoleIsFilledWithoutTheHoleLeaking) {
  const int res = 8;
  geo::VoxelGrid grid = box_shell(res, 2, 6);
  grid.values[((2 * res + 4) * res + 4) * geo::VoxelGrid::kChannels] = 0.0f;  // one voxel of the x = 2 face
  const std::vector<std::uint8_t> solid = geo::solid_occupancy(grid);
  EXPECT_EQ(solid[(4 * res + 4) * res + 4], 1);  // the middle
  EXPECT_EQ(solid[(2 * res + 4) * res + 4], 1);  // the hole
  EXPECT_EQ(solid[(1 * res + 4) * res + 4], 0);  // just outside it
  EXPECT_EQ(std::count(solid.begin(), solid.end(), 1), 5 * 5 * 5);
}

TEST(SolidOccupancy, ABoxWithAnOpenSideIsFilledAsACarWithoutAFloor) {
  // The y = 2 face gone whole: inside, the surface still lies in five of the six directions.
  const int res = 10;
  geo::VoxelGrid grid = box_shell(res, 2, 7);
  for (int x = 2; x <= 7; ++x) {
    for (int z = 2; z <= 7; ++z) grid.values[((x * res + 2) * res + z) * geo::VoxelGrid::kChannels] = 0.0f;
  }
  const std::vector<std::uint8_t> solid = geo::solid_occupancy(grid);
  EXPECT_EQ(solid[(4 * res + 4) * res + 4], 1);
  EXPECT_EQ(solid[(4 * res + 3) * res + 5], 1);
  EXPECT_EQ(solid[(4 * res + 1) * res + 4], 0);  // below the opening: the box is above it only
  EXPECT_EQ(solid[(0 * res + 4) * res + 4], 0);
}

TEST(SolidOccupancy, AFlatPlateStaysAPlate) {
  // Beside a plate the surface lies in one direction only: nothing next to it is filled.
  const int res = 8;
  geo::VoxelGrid grid = box_shell(res, 2, 6);
  std::fill(grid.values.begin(), grid.values.end(), 0.0f);
  for (int y = 2; y <= 6; ++y) {
    for (int z = 2; z <= 6; ++z) grid.values[((4 * res + y) * res + z) * geo::VoxelGrid::kChannels] = 1.0f;
  }
  const std::vector<std::uint8_t> solid = geo::solid_occupancy(grid);
  EXPECT_EQ(std::count(solid.begin(), solid.end(), 1), 25);
  EXPECT_EQ(solid[(3 * res + 4) * res + 4], 0);
}

TEST(SolidOccupancy, VoxelsMeetingOnlyAlongAnEdgeStillCloseTheShell) {
  // A face voxel moved out by one: the gap it leaves touches the outside only along edges.
  const int res = 8;
  geo::VoxelGrid grid = box_shell(res, 2, 6);
  grid.values[((2 * res + 4) * res + 4) * geo::VoxelGrid::kChannels] = 0.0f;
  grid.values[((1 * res + 4) * res + 4) * geo::VoxelGrid::kChannels] = 1.0f;
  const std::vector<std::uint8_t> solid = geo::solid_occupancy(grid);
  EXPECT_EQ(solid[(4 * res + 4) * res + 4], 1);
  EXPECT_EQ(solid[(2 * res + 4) * res + 4], 1);
  EXPECT_EQ(std::count(solid.begin(), solid.end(), 1), 5 * 5 * 5 + 1);
}

TEST(SolidOccupancy, AnEmptyGridIsAllOutside) {
  geo::VoxelGrid grid;
  grid.resolution = 16;
  grid.values.assign(16 * 16 * 16 * geo::VoxelGrid::kChannels, 0.0f);
  const std::vector<std::uint8_t> solid = geo::solid_occupancy(grid);
  ASSERT_EQ(solid.size(), 16u * 16 * 16);
  EXPECT_EQ(std::count(solid.begin(), solid.end(), 0), 16 * 16 * 16);
}

TEST(SolidOccupancy, RefusesAGridOfTheWrongSize) {
  geo::VoxelGrid grid;
  grid.resolution = 4;
  grid.values.assign(4 * 4 * 4, 0.0f);  // one channel instead of five
  EXPECT_NE(auvnet::test::message_of<geo::GeometryError>([&] { geo::solid_occupancy(grid); }).find("64 values"),
            std::string::npos);
}
