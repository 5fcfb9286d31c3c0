#include "auvnet/learn/align2d/align_trainer.h"

#include <gtest/gtest.h>

#include "auvnet/learn/error.h"

namespace align2d = auvnet::learn::align2d;

namespace {

constexpr int kSide = 16;

// Gray 16 x 16 images of one bright blob, shifted a little per image: [count, 1, 16, 16].
torch::Tensor blobs(int count) {
  const torch::Tensor p = align2d::pixel_centres(kSide);
  std::vector<torch::Tensor> images;
  for (int i = 0; i < count; ++i) {
    const torch::Tensor centre = torch::tensor({0.3f * std::sin(i * 1.3f), 0.3f * std::cos(i * 0.7f)});
    images.push_back(torch::exp(-(p - centre).square().sum(1) / 0.1f).reshape({1, kSide, kSide}));
  }
  return torch::stack(images);
}

align2d::AlignNetOptions tiny() {
  align2d::AlignNetOptions o;
  o.encoder = {kSide, {8, 16}, 16, 8};
  o.uv_mapper_width = 32;
  o.generator = {32, 8};
  return o;
}

align2d::TrainOptions fast(int epochs) {
  align2d::TrainOptions o;
  o.epochs = epochs;
  o.prior_epochs = 0;
  o.images_per_step = 4;
  o.pixels_per_image = 128;
  o.learning_rate = 3e-3;
  o.seed = 5;
  return o;
}

}  // namespace

TEST(Align2dTrainer, ReconstructionLossFalls) {
  align2d::Trainer trainer(tiny(), fast(1), blobs(8));
  double first = 0, last = 0;
  const int steps = 60;
  for (int s = 0; s < steps; ++s) {
    const double mse = trainer.step({s % 2 * 4, s % 2 * 4 + 1, s % 2 * 4 + 2, s % 2 * 4 + 3}, false, s).mse;
    if (s < 5) first += mse;
    if (s >= steps - 5) last += mse;
  }
  EXPECT_LT(last, 0.5 * first) << first / 5 << " -> " << last / 5;
}

TEST(Align2dTrainer, ThePriorPullsUvOntoTheCanvasPoints) {
  // 8 images in steps of 4: 2 steps an epoch, so 40 steps in all.
  align2d::TrainOptions options = fast(20);
  options.prior_epochs = 20;
  align2d::Trainer trainer(tiny(), options, blobs(8));
  const align2d::EpochReport start = trainer.train_epoch();
  align2d::EpochReport end;
  while (!trainer.finished()) end = trainer.train_epoch();
  EXPECT_TRUE(start.prior && end.prior);
  EXPECT_LT(end.prior_mse, 0.2 * start.prior_mse) << start.prior_mse << " -> " << end.prior_mse;
}

TEST(Align2dTrainer, TheSameSeedTrainsTheSameWeights) {
  torch::set_num_threads(1);  // the same reduction order in both runs
  align2d::Trainer a(tiny(), fast(1), blobs(8)), b(tiny(), fast(1), blobs(8));
  a.train_epoch();
  b.train_epoch();
  const auto pa = a.model()->parameters(), pb = b.model()->parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t k = 0; k < pa.size(); ++k) EXPECT_TRUE(torch::equal(pa[k], pb[k]));
}

TEST(Align2dTrainer, RejectsImagesOfTheWrongSize) {
  EXPECT_THROW(align2d::Trainer(tiny(), fast(1), torch::zeros({4, 1, 8, 8})), auvnet::learn::LearnError);
  align2d::AlignNetOptions odd = tiny();
  odd.encoder.image_size = 12;
  odd.encoder.channels = {4, 4, 4};
  EXPECT_THROW(align2d::AlignNet{odd}, auvnet::learn::LearnError);
}

TEST(Align2dTrainer, CosineDecayFallsFromTheRateToZero) {
  align2d::TrainOptions options = fast(10);
  options.learning_rate = 1e-3;
  EXPECT_EQ(options.learning_rate_at(7), 1e-3);  // off: constant
  options.cosine_decay = true;
  EXPECT_DOUBLE_EQ(options.learning_rate_at(0), 1e-3);
  EXPECT_NEAR(options.learning_rate_at(5), 0.5e-3, 1e-12);
  EXPECT_LT(options.learning_rate_at(9), 0.03e-3);
  EXPECT_GT(options.learning_rate_at(9), 0);
  // The trainer trains each epoch at its rate (and reports it).
  align2d::Trainer trainer(tiny(), options, blobs(8));
  for (int e = 0; e < 5; ++e) trainer.train_epoch();
  EXPECT_NEAR(trainer.train_epoch().learning_rate, 0.5e-3, 1e-12);
}
