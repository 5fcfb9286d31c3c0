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

namespace {

// Four anchors on the plane z = 0 (normal +z), each with three neighbours a step 0.01 along +x,
// +y and -x: two counter-clockwise triangles per anchor, 1e-4 in area each.
struct PlaneNeighbourhoods {
  learn::BatchTargets truth;
  learn::Batch batch;
  PlaneNeighbourhoods() {
    const float d = 0.01f;
    std::vector<float> xyz;
    const float anchors[4][2] = {{0, 0}, {0.3f, 0}, {0, 0.3f}, {0.3f, 0.3f}};
    for (const auto& a : anchors) xyz.insert(xyz.end(), {a[0], a[1], 0});
    for (const auto& a : anchors) xyz.insert(xyz.end(), {a[0] + d, a[1], 0, a[0], a[1] + d, 0, a[0] - d, a[1], 0});
    truth.points = torch::tensor(xyz).reshape({16, 3});
    truth.normals = torch::tensor({0.f, 0.f, 1.f}).repeat({16, 1});
    truth.colors = torch::zeros({16, 3});
    batch.anchors = 4;
    batch.per_anchor = 3;
    batch.neighbour_start = 4;
    batch.neighbour_valid = torch::ones({4, 3});
    batch.anchor_weight = torch::ones({4});
  }
  // One chart holding every point, uv as given.
  double fold(const torch::Tensor& uv) const {
    learn::AuvNetOutput out = constant_output(16);
    out.uv = uv;
    out.masks = torch::tensor({1.f, 0.f}).repeat({16, 1});
    return learn::compute_losses(out, truth, batch, false).fold.item<double>();
  }
};

}  // namespace

TEST(Losses, FoldIsZeroForAMapThatKeepsItsOrientation) {
  const PlaneNeighbourhoods plane;
  const torch::Tensor xy = plane.truth.points.slice(1, 0, 2);
  EXPECT_EQ(plane.fold(xy), 0.0);
  EXPECT_EQ(plane.fold(xy * torch::tensor({-2.f, 1.f})), 0.0);  // mirrored as a whole: one consistent chart
}

TEST(Losses, FoldIsTheShareOfFlippedArea) {
  const PlaneNeighbourhoods plane;
  torch::Tensor uv = plane.truth.points.slice(1, 0, 2).clone();
  // Mirror the last anchor's neighbours about its x: its two triangles flip, 2 of the 8.
  for (int64_t row : {13, 14, 15}) uv[row][0] = 2 * 0.3f - uv[row][0].item<float>();
  EXPECT_NEAR(plane.fold(uv), 0.25, 1e-4);
  // Weighted 0 by the masks: the flipped triangles belong to no chart that counts.
  learn::AuvNetOutput out = constant_output(16);
  out.uv = uv;
  out.masks = torch::tensor({1.f, 0.f}).repeat({16, 1});
  out.masks.slice(0, 13, 16) = torch::tensor({0.f, 1.f});
  const learn::LossTerms t = learn::compute_losses(out, plane.truth, plane.batch, false);
  EXPECT_NEAR(t.fold.item<double>(), 0.0, 1e-7);
}
