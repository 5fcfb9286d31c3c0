#include "auvnet/geometry/voxelize.h"

#include <gtest/gtest.h>

#include <random>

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
