#include "auvnet/learn/losses.h"

#include <gtest/gtest.h>

namespace learn = auvnet::learn;

namespace {

// Two charts whose outputs are constant: chart 0 all 0.5, chart 1 all 0.
learn::AuvNetOutput constant_output(int64_t n) {
  learn::AuvNetOutput out;
  out.uv = torch::zeros({n, 2});
  out.masks = torch::stack({torch::full({n}, 0.25), torch::full({n}, 0.75)}, 1);
  out.channels = {torch::full({n, 9}, 0.5), torch::zeros({n, 9})};
  return out;
}

learn::Batch no_pairs() {
  learn::Batch batch;
  batch.anchors = 0;
  return batch;
}

}  // namespace

TEST(Losses, ReconstructionIsMaskWeightedPerChart) {
  learn::BatchTargets truth;
  truth.points = torch::full({4, 3}, 0.5);    // xyz target 1.0
  truth.normals = torch::full({4, 3}, -1.0);  // normal target 0.0
  truth.colors = torch::full({4, 3}, 1.0);
  const learn::LossTerms t = learn::compute_losses(constant_output(4), truth, no_pairs(), false);
  // colour: 0.25 * (0.5 - 1)^2 + 0.75 * (0 - 1)^2
  EXPECT_NEAR(t.color.item<double>(), 0.25 * 0.25 + 0.75, 1e-6);
  EXPECT_NEAR(t.normal.item<double>(), 0.25 * 0.25, 1e-6);  // chart 1 is exactly right
  EXPECT_NEAR(t.xyz.item<double>(), 0.25 * 0.25 + 0.75, 1e-6);
  EXPECT_EQ(t.prior.item<double>(), 0.0);  // no prior targets
  EXPECT_EQ(t.smooth.item<double>(), 0.0);
}

TEST(Losses, PriorMaskStandsInWhileThePriorIsActive) {
  learn::BatchTargets truth;
  truth.points = torch::zeros({2, 3});
  truth.normals = torch::zeros({2, 3});
  truth.colors = torch::full({2, 3}, 0.5);
  truth.prior_masks = torch::tensor({{1.0f, 0.0f}, {1.0f, 0.0f}});
  truth.prior_uv = torch::tensor({{0.3f, 0.4f}, {0.0f, 0.0f}});
  const learn::LossTerms active = learn::compute_losses(constant_output(2), truth, no_pairs(), true);
  EXPECT_NEAR(active.color.item<double>(), 0.0, 1e-7);  // all weight on chart 0, which is right
  // (m - n)^2 = (0.25 - 1)^2 for both points, |uv - t|^2 = 0.25 and 0, averaged.
  EXPECT_NEAR(active.prior.item<double>(), 0.5625 + 0.125, 1e-6);
  const learn::LossTerms inactive = learn::compute_losses(constant_output(2), truth, no_pairs(), false);
  EXPECT_NEAR(inactive.color.item<double>(), 0.75 * 0.25, 1e-6);
}

TEST(Losses, SmoothnessComparesNeighbourDistancesIn3dAndUv) {
  // Anchors 0 and 1; anchor 0's neighbours at rows 2, 3; anchor 1's at rows 4 (valid) and 5 (not).
  learn::BatchTargets truth;
  truth.points = torch::tensor({{0.f, 0.f, 0.f}, {1.f, 0.f, 0.f}, {0.1f, 0.f, 0.f}, {0.f, 0.2f, 0.f},
                                {1.f, 0.f, 0.3f}, {9.f, 9.f, 9.f}});
  truth.normals = torch::zeros({6, 3});
  truth.colors = torch::zeros({6, 3});
  learn::AuvNetOutput out = constant_output(6);
  out.uv = torch::tensor({{0.f, 0.f}, {5.f, 5.f}, {0.1f, 0.f}, {0.f, 0.5f}, {5.f, 5.f}, {0.f, 0.f}});
  learn::Batch batch;
  batch.anchors = 2;
  batch.per_anchor = 2;
  batch.neighbour_start = 2;
  batch.neighbour_valid = torch::tensor({{1.f, 1.f}, {1.f, 0.f}});
  batch.anchor_weight = torch::tensor({0.5f, 0.25f});
  const learn::LossTerms t = learn::compute_losses(out, truth, batch, false);
  // Anchor 0: |0.1 - 0.1| and |0.2 - 0.5| -> mean 0.15, weight 0.5. Anchor 1: |0.3 - 0| -> 0.3,
  // weight 0.25 (the invalid pair ignored). Mean over anchors: (0.075 + 0.075) / 2.
  EXPECT_NEAR(t.smooth.item<double>(), 0.075, 1e-6);
}
