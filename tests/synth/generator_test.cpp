// The learned texture generator: its networks' shapes, a toy training run, seeded sampling, the
// model file, and DiffAugment's gradients. Tiny networks on 16 px images: seconds on 2 cores.
#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>

#include <fstream>

#include "auvnet/synth/error.h"
#include "auvnet/synth/generator_model.h"
#include "diff_augment.h"
#include "generator_network.h"
#include "test_meshes.h"

namespace auvnet::synth {
namespace {

// 8 flat 16 x 16 textures, half orange and half blue: a distribution with a known mean colour.
TextureSet gen_two_colours() {
  TextureSet set;
  set.images = torch::empty({8, 3, 16, 16});
  const torch::Tensor orange = torch::tensor({0.9f, 0.5f, 0.1f}).view({3, 1, 1});
  const torch::Tensor blue = torch::tensor({0.1f, 0.3f, 0.8f}).view({3, 1, 1});
  for (int i = 0; i < 8; ++i) {
    set.images[i].copy_((i % 2 == 0 ? orange : blue).expand({3, 16, 16}));
    set.names.push_back("shape" + std::to_string(i));
  }
  set.charts = 1;
  set.chart_size = 16;
  return set;
}

GeneratorOptions gen_tiny_options(int steps) {
  GeneratorOptions o;
  o.steps = steps;
  o.batch = 4;
  o.latent = 16;
  o.channels = 16;
  o.mapping_layers = 2;
  o.learning_rate = 0.002;
  o.r1_every = 4;
  o.projection_steps = 30;
  o.seed = 7;
  return o;
}

// One model trained for the tests that only need some trained generator.
const GeneratorModel& gen_trained_model() {
  static const std::unique_ptr<GeneratorModel> model = GeneratorModel::train(gen_two_colours(), gen_tiny_options(20));
  return *model;
}

TEST(GeneratorNetwork, HasTheShapesItClaimsForOneTwoAndFourCharts) {
  for (const auto& [rows, cols] : std::vector<std::pair<int, int>>{{1, 1}, {1, 2}, {2, 2}}) {
    NetworkLayout layout;
    layout.latent = 8;
    layout.channels = 16;
    layout.mapping_layers = 2;
    layout.rows = rows;
    layout.cols = cols;
    layout.chart_size = 16;
    GeneratorNetwork generator(layout);
    DiscriminatorNetwork discriminator(layout);
    at::Generator rng = at::detail::createCPUGenerator(1);
    const torch::Tensor w = generator->map(torch::randn({3, 8}, rng), 1.0);
    EXPECT_EQ(w.sizes(), torch::IntArrayRef({3, 8}));
    const std::vector<torch::Tensor> noise = generator->draw_noise(3, rng, torch::kCPU);
    ASSERT_EQ(noise.size(), 5u);  // the 4 x 4 layer, then two per block (8 and 16 px)
    EXPECT_EQ(noise[0].sizes(), torch::IntArrayRef({3, 1, 4 * rows, 4 * cols}));
    const torch::Tensor images = generator->synthesize(w, noise);
    EXPECT_EQ(images.sizes(), torch::IntArrayRef({3, 3, 16 * rows, 16 * cols}));
    EXPECT_EQ(discriminator->forward(images).sizes(), torch::IntArrayRef({3, 1}));
  }
}

TEST(GeneratorNetwork, RefusesAChartSizeNotFourTimesAPowerOfTwo) {
  NetworkLayout layout;
  layout.chart_size = 48;
  EXPECT_THROW(GeneratorNetwork{layout}, SynthError);
}

TEST(GeneratorNetwork, MinibatchStddevAddsOneChannelThatSeesVariety) {
  const torch::Tensor same = torch::ones({4, 2, 4, 4});
  const torch::Tensor varied = torch::arange(4.0).view({4, 1, 1, 1}).expand({4, 2, 4, 4});
  EXPECT_EQ(append_minibatch_stddev(same).size(1), 3);
  EXPECT_LT(append_minibatch_stddev(same)[0][2].mean().item<double>(), 1e-3);
  EXPECT_GT(append_minibatch_stddev(varied)[0][2].mean().item<double>(), 1.0);
}

// Without augmentation, which hides exact colours from the discriminator and so needs far longer
// than a test to be matched (the real runs keep it; gen_trained_model covers its code path).
TEST(GeneratorTraining, DiscriminatorLearnsAndSamplesMoveTowardTheDataColours) {
  const TextureSet set = gen_two_colours();
  std::vector<GeneratorProgress> steps;
  GeneratorOptions options = gen_tiny_options(60);
  options.augment = false;
  const std::unique_ptr<GeneratorModel> model =
      GeneratorModel::train(set, options, [&](const GeneratorProgress& p) { steps.push_back(p); });
  ASSERT_EQ(steps.size(), 60u);
  EXPECT_EQ(steps.back().step, 60);
  const auto mean_loss = [&](size_t from, size_t to) {
    double sum = 0;
    for (size_t i = from; i < to; ++i) sum += steps[i].discriminator_loss;
    return sum / static_cast<double>(to - from);
  };
  EXPECT_LT(mean_loss(40, 60), mean_loss(0, 5) - 0.1);
  EXPECT_GT(steps[3].r1, 0.0);  // step 4 of r1_every 4
  EXPECT_EQ(steps[4].r1, 0.0);

  // Each sample's mean colour against the nearer of the two data colours: a generator that
  // learned something paints flat orange or flat blue, one that did not paints grey noise.
  const torch::Tensor colours = set.images.index({torch::indexing::Slice(0, 2)}).mean({2, 3});  // orange, blue
  const auto off_colour = [&](const GeneratorModel& m) {
    const torch::Tensor means = m.sample(32, 3).mean({2, 3});
    return torch::cdist(means, colours).amin(1).mean().item<double>();
  };
  options.steps = 1;
  EXPECT_LT(off_colour(*model), off_colour(*GeneratorModel::train(set, options)) - 0.05);
}

TEST(GeneratorModel, SamplingIsSeeded) {
  const GeneratorModel& model = gen_trained_model();
  const torch::Tensor a = model.sample(3, 11), b = model.sample(3, 11), c = model.sample(3, 12);
  EXPECT_EQ(a.sizes(), torch::IntArrayRef({3, 3, 16, 16}));
  EXPECT_TRUE(torch::equal(a, b));
  EXPECT_FALSE(torch::allclose(a, c));
  EXPECT_GE(a.min().item<double>(), 0.0);
  EXPECT_LE(a.max().item<double>(), 1.0);
  EXPECT_EQ(model.charts(), 1);
  EXPECT_EQ(model.chart_size(), 16);
  EXPECT_EQ(model.kind(), "generator");
}

TEST(GeneratorModel, SaveLoadRoundTripGivesIdenticalSamples) {
  const test::ScratchDir dir;
  const GeneratorModel& model = gen_trained_model();
  model.save(dir / "model.pt");
  const std::unique_ptr<GeneratorModel> loaded = GeneratorModel::load(dir / "model.pt");
  EXPECT_TRUE(torch::equal(model.sample(4, 5), loaded->sample(4, 5)));
  EXPECT_EQ(loaded->charts(), 1);
  EXPECT_EQ(loaded->chart_size(), 16);
  EXPECT_EQ(loaded->options().projection_steps, model.options().projection_steps);
}

TEST(GeneratorModel, DamagedOrMissingFileGivesSynthErrorNamingIt) {
  const test::ScratchDir dir;
  gen_trained_model().save(dir / "model.pt");
  const std::string bytes = test::read_file(dir / "model.pt");
  ASSERT_GT(bytes.size(), 1000u);
  const auto expect_refused = [](const std::filesystem::path& file) {
    try {
      GeneratorModel::load(file);
      ADD_FAILURE() << file << " loaded";
    } catch (const SynthError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
  };
  test::write_file(dir / "truncated.pt", bytes.substr(0, bytes.size() / 2));
  expect_refused(dir / "truncated.pt");
  std::string overwritten = bytes;  // weights bytes changed in place: only the checksum sees it
  for (size_t i = bytes.size() / 2; i < bytes.size() / 2 + 64; ++i) overwritten[i] = '\x55';
  test::write_file(dir / "overwritten.pt", overwritten);
  expect_refused(dir / "overwritten.pt");
  expect_refused(dir / "missing.pt");
}

TEST(GeneratorModel, InterpolationRunsFromOneTextureToTheOther) {
  const TextureSet set = gen_two_colours();
  const GeneratorModel& model = gen_trained_model();
  const torch::Tensor path = model.interpolate(set.images[0], set.images[1], 4);
  EXPECT_EQ(path.sizes(), torch::IntArrayRef({4, 3, 16, 16}));
  const auto error = [&](int k, int image) { return (path[k] - set.images[image]).square().mean().item<double>(); };
  EXPECT_LT(error(0, 0), error(0, 1));
  EXPECT_LT(error(3, 1), error(3, 0));
  EXPECT_THROW(model.interpolate(set.images[0], set.images[1], 1), SynthError);
}

TEST(DiffAugment, IsSeededAndKeepsGradientsFlowing) {
  const torch::Tensor images = (torch::rand({2, 3, 16, 32}, at::detail::createCPUGenerator(3)) * 2 - 1).requires_grad_(true);
  at::Generator a = at::detail::createCPUGenerator(9), b = at::detail::createCPUGenerator(9);
  const torch::Tensor augmented = diff_augment(images, a);
  EXPECT_EQ(augmented.sizes(), images.sizes());
  EXPECT_TRUE(torch::equal(augmented, diff_augment(images, b)));
  EXPECT_FALSE(torch::allclose(augmented, images));
  augmented.square().sum().backward();
  ASSERT_TRUE(images.grad().defined());
  EXPECT_TRUE(torch::isfinite(images.grad()).all().item<bool>());
  EXPECT_GT(images.grad().abs().sum().item<double>(), 0.0);
}

}  // namespace
}  // namespace auvnet::synth
