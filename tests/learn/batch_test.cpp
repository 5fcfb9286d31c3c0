#include "auvnet/learn/batch.h"

#include <gtest/gtest.h>

#include "auvnet/learn/error.h"
#include "synthetic_shapes.h"

namespace learn = auvnet::learn;

TEST(Batch, NeighboursComeFromTheAnchorsLists) {
  const learn::TrainingShape shape = auvnet::test::ellipsoid("e", 600, {0.4f, 0.2f, 0.3f}, 8, 1);
  const learn::Batch batch = learn::sample_batch(shape, {200, 30, 3}, 7);
  ASSERT_EQ(batch.indices.size(0), 200);
  EXPECT_EQ(batch.anchors, 30);
  EXPECT_EQ(batch.neighbour_start, 200 - 90);
  const auto idx = batch.indices.accessor<int64_t, 1>();
  const auto lists = shape.neighbours.accessor<int64_t, 2>();
  for (int64_t a = 0; a < batch.anchors; ++a) {
    EXPECT_EQ(idx[a], idx[0] + a);  // a contiguous slice
    for (int64_t j = 0; j < 3; ++j) {
      const int64_t n = idx[batch.neighbour_start + a * 3 + j];
      if (batch.neighbour_valid[a][j].item<float>() == 0.0f) continue;
      bool listed = false;
      for (int64_t c = 0; c < shape.neighbours.size(1); ++c) listed |= lists[idx[a]][c] == n;
      EXPECT_TRUE(listed) << n << " is not a neighbour of " << idx[a];
    }
  }
  EXPECT_TRUE(torch::equal(batch.indices, learn::sample_batch(shape, {200, 30, 3}, 7).indices));
  EXPECT_FALSE(torch::equal(batch.indices, learn::sample_batch(shape, {200, 30, 3}, 8).indices));
}

TEST(Batch, TooFewPointsIsAClearError) {
  const learn::TrainingShape shape = auvnet::test::ellipsoid("small", 100, {0.4f, 0.2f, 0.3f}, 8, 1);
  try {
    learn::sample_batch(shape, {500, 10, 2}, 0);
    FAIL();
  } catch (const learn::LearnError& e) {
    EXPECT_NE(std::string(e.what()).find("small"), std::string::npos);
  }
}
