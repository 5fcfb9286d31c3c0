#include "auvnet/learn/trainer.h"

#include <c10/core/CPUAllocator.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "auvnet/learn/cpu_allocator.h"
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
    // Stopped in the middle of the second epoch (after its first of two steps), as Ctrl-C does:
    // the resumed run must carry on with the epoch's half-summed losses and its next shape.
    int steps = 0;
    learn::TrainCallbacks stop_mid_epoch;
    stop_mid_epoch.on_step = [&](int, int) { ++steps; };
    stop_mid_epoch.should_stop = [&] { return steps == 3; };
    ASSERT_FALSE(first.train(stop_mid_epoch));
    first.save(file, {{"note", "half way"}});
  }
  learn::Trainer resumed(auvnet::test::tiny_model(16), fast_options(), schedule, two_shapes(), torch::kCPU);
  EXPECT_EQ(resumed.load(file).at("note"), "half way");
  EXPECT_EQ(resumed.epoch(), 1);
  EXPECT_EQ(resumed.step_in_epoch(), 1);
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

namespace {

// Copies of every parameter, to compare bit for bit after training.
std::vector<torch::Tensor> snapshot(const std::vector<torch::Tensor>& parameters) {
  std::vector<torch::Tensor> copies;
  for (const torch::Tensor& p : parameters) copies.push_back(p.detach().clone());
  return copies;
}

bool bit_identical(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!torch::equal(a[i], b[i])) return false;
  }
  return true;
}

std::vector<torch::Tensor> generator_parameters(learn::AuvNet& model) {
  std::vector<torch::Tensor> all;
  for (learn::BasisGenerator& g : model->generators) {
    for (const torch::Tensor& p : g->parameters()) all.push_back(p);
  }
  return all;
}

}  // namespace

TEST(Trainer, FrozenGeneratorsStayBitIdenticalWhileTheRestLearns) {
  learn::TrainingOptions options = fast_options();
  options.freeze_generators = true;
  learn::Trainer trainer(auvnet::test::tiny_model(16), options, {{{2, {1, 0.5, 10, 10, 1}, -1}}}, two_shapes(),
                         torch::kCPU);
  const auto generators = snapshot(generator_parameters(trainer.model()));
  const auto uv_mapper = snapshot(trainer.model()->uv_mapper->parameters());
  ASSERT_TRUE(trainer.train({}));
  EXPECT_TRUE(bit_identical(generators, snapshot(generator_parameters(trainer.model()))));
  EXPECT_FALSE(bit_identical(uv_mapper, snapshot(trainer.model()->uv_mapper->parameters())));
}

TEST(Trainer, AnUntexturedShapeLearnsNothingFromItsColours) {
  torch::set_num_threads(1);
  // Two copies of one shape with different colours: untextured, their steps must be identical.
  learn::TrainingShape a = auvnet::test::ellipsoid("a", 800, {0.45f, 0.3f, 0.4f}, 16, 1), b = a;
  b.colors = torch::rand_like(a.colors);
  a.textured = b.textured = false;
  const learn::LossWeights weights{1, 0.5, 10, 10, 1};
  learn::Trainer first(auvnet::test::tiny_model(16), fast_options(), {{{1, weights, -1}}}, {a}, torch::kCPU);
  learn::Trainer second(auvnet::test::tiny_model(16), fast_options(), {{{1, weights, -1}}}, {b}, torch::kCPU);
  for (int s = 0; s < 3; ++s) {
    first.step(first.shapes()[0], weights, static_cast<std::uint64_t>(s));
    second.step(second.shapes()[0], weights, static_cast<std::uint64_t>(s));
  }
  EXPECT_TRUE(bit_identical(snapshot(first.model()->parameters()), snapshot(second.model()->parameters())));
  // Textured, the same two differ after one step: the test can fail.
  a.textured = b.textured = true;
  learn::Trainer third(auvnet::test::tiny_model(16), fast_options(), {{{1, weights, -1}}}, {a}, torch::kCPU);
  learn::Trainer fourth(auvnet::test::tiny_model(16), fast_options(), {{{1, weights, -1}}}, {b}, torch::kCPU);
  third.step(third.shapes()[0], weights, 0);
  fourth.step(fourth.shapes()[0], weights, 0);
  EXPECT_FALSE(bit_identical(snapshot(third.model()->parameters()), snapshot(fourth.model()->parameters())));
}

TEST(Trainer, StartsFromAnotherRunsModel) {
  const learn::Schedule schedule{{{1, {1, 0.5, 10, 10, 1}, -1}}};
  learn::Trainer source(auvnet::test::tiny_model(16), fast_options(), schedule, two_shapes(), torch::kCPU);
  ASSERT_TRUE(source.train({}));
  const auto file = scratch("start.pt");
  source.save(file);
  learn::TrainingOptions other = fast_options();
  other.seed = 99;  // another initialisation, other shapes: only the parameters are taken
  other.freeze_generators = true;
  learn::Trainer target(auvnet::test::tiny_model(16), other, schedule, {two_shapes()[0]}, torch::kCPU);
  target.load_model(file);
  EXPECT_TRUE(bit_identical(snapshot(source.model()->parameters()), snapshot(target.model()->parameters())));
  EXPECT_FALSE(target.model()->generators[0]->parameters()[0].requires_grad());
  EXPECT_THROW(target.load_model(scratch("absent.pt")), learn::LearnError);
  std::filesystem::remove(file);
}

// A library constructor must not change the process for the program around it: the caching CPU
// allocator is the program's choice (auv-fit makes it), not the trainer's.
TEST(Trainer, LeavesTheCpuAllocatorToTheProgram) {
  c10::Allocator* const before = c10::GetCPUAllocator();
  learn::Trainer trainer(auvnet::test::tiny_model(16), fast_options(), {{{1, {1, 0, 0, 0, 0}, -1}}}, two_shapes(),
                         torch::kCPU);
  trainer.step(trainer.shapes()[0], trainer.schedule().stages[0].weights, 0);
  EXPECT_EQ(c10::GetCPUAllocator(), before);
  learn::use_caching_cpu_allocator();  // the opt-in does switch it
  EXPECT_NE(c10::GetCPUAllocator(), before);
}

TEST(Trainer, OpensTheGeneratorsBandsAsTheScheduleSays) {
  learn::ModelOptions model = auvnet::test::tiny_model(16);
  model.generator_octaves = 4;
  learn::Schedule schedule{{{1, {1, 0.5, 10, 10, 1}, -1}, {2, {1, 0.5, 1, 1, 0}, -1}}};
  schedule.stages[0].bands = 0;
  learn::Trainer trainer(model, fast_options(), schedule, two_shapes(), torch::kCPU);
  std::vector<double> open;  // bands open in each epoch, seen at its end
  learn::TrainCallbacks callbacks;
  callbacks.on_epoch = [&](const learn::EpochReport&) { open.push_back(trainer.model()->band_progress()); };
  ASSERT_TRUE(trainer.train(callbacks));
  EXPECT_EQ(open, (std::vector<double>{0, 2, 4}));
}
