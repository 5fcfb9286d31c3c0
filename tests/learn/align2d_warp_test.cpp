#include "auvnet/learn/io/align2d_warp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "auvnet/common/random.h"
#include "auvnet/learn/error.h"

namespace align2d = auvnet::learn::align2d;

TEST(Align2dWarp, TheSameSeedGivesTheSameWarpAndAnotherSeedAnother) {
  const align2d::Warp a = align2d::random_warp(128, 0.12, 7), b = align2d::random_warp(128, 0.12, 7);
  const align2d::Warp c = align2d::random_warp(128, 0.12, 8);
  EXPECT_EQ(cv::norm(a.h - b.h), 0);
  EXPECT_GT(cv::norm(a.h - c.h), 1e-3);
}

TEST(Align2dWarp, MovesEachCornerByAtMostTheJitter) {
  const double jitter = 0.12, side = 128, s = side - 1;
  const cv::Point2d corners[4] = {{0, 0}, {s, 0}, {s, s}, {0, s}};
  double largest = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const align2d::Warp warp = align2d::random_warp(128, jitter, seed);
    for (const cv::Point2d& corner : corners) {
      const cv::Point2d moved = warp.apply(corner);
      largest = std::max({largest, std::abs(moved.x - corner.x), std::abs(moved.y - corner.y)});
    }
  }
  EXPECT_LE(largest, jitter * side + 1e-3);
  EXPECT_GT(largest, 0.8 * jitter * side);  // the jitter is used, not just bounded
  const align2d::Warp none = align2d::random_warp(128, 0, 3);
  EXPECT_LT(cv::norm(none.h - cv::Matx33d::eye()), 1e-9);
}

TEST(Align2dWarp, TheInverseUndoesTheWarp) {
  auvnet::Random random(1);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const align2d::Warp warp = align2d::random_warp(128, 0.2, seed), back = warp.inverse();
    for (int k = 0; k < 10; ++k) {
      const cv::Point2d p{random.uniform() * 127, random.uniform() * 127};
      const cv::Point2d q = back.apply(warp.apply(p));
      EXPECT_LT(cv::norm(q - p), 1e-9);
    }
    EXPECT_GT(cv::determinant(warp.h), 0);  // keeps the orientation
  }
}

TEST(Align2dWarp, RejectsJitterThatCouldFoldTheCanvas) {
  EXPECT_THROW(align2d::random_warp(128, 0.25, 0), auvnet::learn::LearnError);
  EXPECT_THROW(align2d::random_warp(128, -0.1, 0), auvnet::learn::LearnError);
}
