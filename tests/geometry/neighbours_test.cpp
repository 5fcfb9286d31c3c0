#include "auvnet/geometry/neighbours.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace geo = auvnet::geometry;

namespace {

geo::PointMatrix random_points(int n, unsigned seed) {
  geo::PointMatrix points(n, 3);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coordinate(-0.5f, 0.5f);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) points(i, k) = coordinate(rng);
  }
  return points;
}

}  // namespace

TEST(Neighbours, CountsAndListsMatchBruteForce) {
  const geo::PointMatrix points = random_points(2000, 1);
  const float radius = 0.1f;
  const int k = 6;
  const geo::NeighbourLists lists = geo::find_neighbours(points, radius, k, 5);
  ASSERT_EQ(lists.indices.rows(), 2000);
  ASSERT_EQ(lists.indices.cols(), k);
  for (int i = 0; i < 2000; ++i) {
    std::set<int> within;
    for (int j = 0; j < 2000; ++j) {
      if (j != i && (points.row(i) - points.row(j)).squaredNorm() < radius * radius) within.insert(j);
    }
    ASSERT_EQ(lists.counts[i], static_cast<int>(within.size())) << "point " << i;
    std::set<int> listed;
    for (int c = 0; c < k; ++c) {
      const int j = lists.indices(i, c);
      if (c < static_cast<int>(within.size())) {
        EXPECT_TRUE(within.count(j)) << "listed " << j << " is not a neighbour of " << i;
        listed.insert(j);
      } else {
        EXPECT_EQ(j, -1);
      }
    }
    EXPECT_EQ(listed.size(), std::min<size_t>(within.size(), k)) << "duplicates in the list of " << i;
  }
}

TEST(Neighbours, SubsetIsUniformAmongNeighbours) {
  // One centre with 10 neighbours and room for 2: each neighbour is listed 1/5 of the time.
  geo::PointMatrix points(11, 3);
  points.setZero();
  for (int j = 1; j <= 10; ++j) points(j, 0) = 0.001f * static_cast<float>(j);
  std::vector<int> hits(11, 0);
  const int trials = 2000;
  for (int seed = 0; seed < trials; ++seed) {
    const geo::NeighbourLists lists = geo::find_neighbours(points, 0.05f, 2, static_cast<std::uint64_t>(seed));
    ++hits[lists.indices(0, 0)];
    ++hits[lists.indices(0, 1)];
  }
  for (int j = 1; j <= 10; ++j) EXPECT_NEAR(hits[j], trials / 5, 5 * std::sqrt(trials * 0.2 * 0.8)) << j;
}

TEST(Neighbours, SameSeedSameLists) {
  const geo::PointMatrix points = random_points(500, 2);
  EXPECT_EQ(geo::find_neighbours(points, 0.2f, 4, 9).indices, geo::find_neighbours(points, 0.2f, 4, 9).indices);
}
