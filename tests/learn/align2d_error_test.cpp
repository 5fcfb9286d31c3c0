#include "auvnet/learn/align2d/alignment_error.h"

#include <gtest/gtest.h>

#include <cmath>

#include "auvnet/learn/error.h"

namespace align2d = auvnet::learn::align2d;

namespace {

// A 5 x 4 grid of canonical points in [-0.6, 0.6] x [-0.5, 0.5]: [C, 2].
torch::Tensor grid() {
  const auto g = torch::meshgrid({torch::linspace(-0.5, 0.5, 4), torch::linspace(-0.6, 0.6, 5)}, "ij");
  return torch::stack({g[1].flatten(), g[0].flatten()}, 1).to(torch::kFloat64);
}

const double kShift[3][2] = {{0.1, -0.05}, {-0.08, 0.02}, {0.01, 0.12}};

// H_i(c) = c + t_i, the warps of three images.
torch::Tensor translated(const torch::Tensor& c) {
  std::vector<torch::Tensor> images;
  for (const auto& t : kShift) images.push_back(c + torch::tensor({t[0], t[1]}, torch::kFloat64));
  return torch::stack(images);
}

}  // namespace

TEST(AlignmentError, IsZeroWhenEveryImageLandsOnTheSameUv) {
  const torch::Tensor c = grid();
  // A map that undoes the translations exactly, then applies one common map (a rotation and a
  // shrink): still perfect alignment.
  const torch::Tensor undone = translated(c) - torch::tensor({{kShift[0][0], kShift[0][1]},
                                                              {kShift[1][0], kShift[1][1]},
                                                              {kShift[2][0], kShift[2][1]}}, torch::kFloat64).unsqueeze(1);
  EXPECT_LT(align2d::alignment_error(undone), 1e-12);
  const torch::Tensor common = torch::stack({0.3 * c.select(1, 1), -0.3 * c.select(1, 0)}, 1);
  EXPECT_LT(align2d::alignment_error(common.unsqueeze(0).expand({3, -1, -1})), 1e-12);
}

TEST(AlignmentError, TheIdentityMapOfTranslatedImagesGivesTheShiftsOverTheGridsSpread) {
  const torch::Tensor c = grid();
  // By hand: every point deviates by t_i - mean t, so the numerator is the RMS of those; the means
  // are c + mean t, whose spread is the grid's.
  double mean[2] = {0, 0};
  for (const auto& t : kShift) mean[0] += t[0] / 3, mean[1] += t[1] / 3;
  double deviation = 0;
  for (const auto& t : kShift) deviation += (std::pow(t[0] - mean[0], 2) + std::pow(t[1] - mean[1], 2)) / 3;
  double spread = 0;
  const auto g = c.accessor<double, 2>();
  for (int64_t k = 0; k < c.size(0); ++k) spread += (g[k][0] * g[k][0] + g[k][1] * g[k][1]) / c.size(0);
  const double e0 = std::sqrt(deviation) / std::sqrt(spread);
  EXPECT_NEAR(align2d::alignment_error(translated(c)), e0, 1e-9);
  // Shrinking the whole UV space does not change it.
  EXPECT_NEAR(align2d::alignment_error(0.01 * translated(c)), e0, 1e-9);
}

TEST(AlignmentError, RejectsUnusableInput) {
  EXPECT_THROW(align2d::alignment_error(torch::zeros({1, 4, 2})), auvnet::learn::LearnError);  // one image
  EXPECT_THROW(align2d::alignment_error(torch::zeros({3, 4, 3})), auvnet::learn::LearnError);
  EXPECT_THROW(align2d::alignment_error(torch::zeros({3, 4, 2})), auvnet::learn::LearnError);  // no spread
}
