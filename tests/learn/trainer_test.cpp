#include "auvnet/learn/trainer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "auvnet/learn/error.h"
#include "synthetic_shapes.h"

namespace learn = auvnet::learn;

namespace {

std::vector<learn::TrainingShape> two_shapes() {
  return {auvnet::test::ellipsoid("round", 800, {0.45f, 0.3f, 0.4f}, 16, 1),
          auvnet::test::ellipsoid("flat", 800, {0.45f, 0.15f, 0.3f}, 16, 2)};
}

learn::TrainingOptions fast_options() {
  learn::TrainingOptions options;
  options.learning_rate = 5e-3;
  options.batch = {256, 32, 4};
  options.seed = 3;
  return options;
}

float term(const learn::LossTerms& t, int which) {
  const torch::Tensor terms[] = {t.color, t.normal, t.xyz, t.smooth, t.prior};
  return terms[which].item<float>();
}

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("auvnet-trainer-" + std::to_string(::getpid()) + "-" + name);
}

}  // namespace

TEST(Trainer, EachLossTermFallsWhenTrainedAlone) {
  const char* names[] = {"color", "normal", "xyz", "smooth", "prior"};
  for (int which = 0; which < 5; ++which) {
    learn::LossWeights weights{0, 0, 0, 0, 0};
    double* w[] = {&weights.color, &weights.normal, &weights.xyz, &weights.smooth, &weights.prior};
    *w[which] = 1;
    learn::Trainer trainer(auvnet::test::tiny_model(16), fast_options(), {{{1, weights, -1}}}, two_shapes(), torch::kCPU);
    float first = 0, last = 0;
    const int steps = 60;
    for (int s = 0; s < steps; ++s) {
      const float value = term(trainer.step(trainer.shapes()[s % 2], weights, static_cast<std::uint64_t>(s)), which);
      if (s < 5) first += value;
      if (s >= steps - 5) last += value;
    }
    EXPECT_LT(last, 0.8f * first) << names[which] << ": " << first / 5 << " -> " << last / 5;
  }
}

TEST(Trainer, ResumingGivesTheSameParametersAsTrainingStraight) {
  torch::set_num_threads(1);  // the same reduction order in both runs
  const learn::Schedule schedule{{{1, {1, 0.5, 10, 10, 1}, -1}, {1, {1, 0.5, 1, 1, 0}, -1}}};
  learn::Trainer straight(auvnet::test::tiny_model(16), fast_options(), schedule, two_shapes(), torch::kCPU);
  ASSERT_TRUE(straight.train({}));

  const auto file = scratch("resume.pt");
  {
    learn::Trainer first(auvnet::test::tiny_model(16), fast_options(), schedule, two_shapes(), torch::kCPU);
    int epochs = 0;
    learn::TrainCallbacks stop_after_one;
    stop_after_one.on_epoch = [&](const learn::EpochReport&) { ++epochs; };
    stop_after_one.should_stop = [&] { return epochs == 1; };
    ASSERT_FALSE(first.train(stop_after_one));
    first.save(file, {{"note", "half way"}});
  }
  learn::Trainer resumed(auvnet::test::tiny_model(16), fast_options(), schedule, two_shapes(), torch::kCPU);
  EXPECT_EQ(resumed.load(file).at("note"), "half way");
  EXPECT_EQ(resumed.epoch(), 1);
  ASSERT_TRUE(resumed.train({}));
  std::filesystem::remove(file);

  const auto a = straight.model()->named_parameters();
  const auto b = resumed.model()->named_parameters();
  ASSERT_EQ(a.size(), b.size());
  for (const auto& item : a) EXPECT_TRUE(torch::equal(item.value(), b[item.key()])) << item.key();
}

TEST(Trainer, ACheckpointOfOtherShapesIsRefused) {
  const learn::Schedule schedule{{{1, {}, -1}}};
  const auto file = scratch("other.pt");
  learn::Trainer(auvnet::test::tiny_model(16), fast_options(), schedule, two_shapes(), torch::kCPU).save(file);
  auto shapes = two_shapes();
  shapes[1].name = "renamed";
  learn::Trainer other(auvnet::test::tiny_model(16), fast_options(), schedule, shapes, torch::kCPU);
  EXPECT_THROW(other.load(file), learn::LearnError);
  EXPECT_THROW(other.load(scratch("absent.pt")), learn::LearnError);
  std::filesystem::remove(file);
}
