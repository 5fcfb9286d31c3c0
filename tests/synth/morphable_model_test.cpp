// The linear morphable model on a small random texture set (12 textures of 2 charts, 8 px each):
// exact reconstruction, its Gaussian's spread, seeds, interpolation, and its file.
#include "auvnet/synth/morphable_model.h"

#include <gtest/gtest.h>

#include <ATen/CPUGeneratorImpl.h>

#include "auvnet/synth/error.h"
#include "test_meshes.h"

namespace fs = std::filesystem;

namespace auvnet::synth {
namespace {

// Textures with a dominant direction (a brightness shift) over noise, so that the components'
// variances differ clearly.
TextureSet morphable_test_set() {
  at::Generator generator = at::make_generator<at::CPUGeneratorImpl>(42);
  TextureSet set;
  set.charts = 2;
  set.chart_size = 8;
  const torch::Tensor brightness = torch::rand({12, 1, 1, 1}, generator) * 0.4;
  set.images = (0.3 + brightness + 0.2 * torch::rand({12, 3, 8, 16}, generator)).clamp(0, 1);
  for (int i = 0; i < 12; ++i) set.names.push_back("t" + std::to_string(i));
  return set;
}

std::string morphable_test_error(const std::function<void()>& call) {
  try {
    call();
  } catch (const SynthError& e) {
    return e.what();
  }
  return "(no SynthError)";
}

TEST(Morphable, ReproducesTrainingTexturesWithAllComponents) {
  const TextureSet set = morphable_test_set();
  const MorphableModel model = MorphableModel::fit(set, 0);
  EXPECT_EQ(model.components(), 11);
  EXPECT_EQ(model.kind(), "linear");
  EXPECT_EQ(model.charts(), 2);
  EXPECT_EQ(model.chart_size(), 8);
  const torch::Tensor coefficients = model.encode(set.images);
  ASSERT_EQ(coefficients.sizes(), (std::vector<int64_t>{12, 11}));
  EXPECT_LT((model.decode(coefficients) - set.images).abs().max().item<float>(), 1e-4f);
}

TEST(Morphable, StddevsAreTheTrainingSpreadAlongEachComponent) {
  const TextureSet set = morphable_test_set();
  const MorphableModel model = MorphableModel::fit(set, 0);
  const torch::Tensor coefficients = model.encode(set.images);
  EXPECT_LT(coefficients.mean(0).abs().max().item<float>(), 1e-4f);
  EXPECT_TRUE(torch::allclose(coefficients.std(0, /*unbiased=*/true), model.stddevs(), 1e-4, 1e-6));
  const torch::Tensor share = model.explained_variance();
  EXPECT_NEAR(share.sum().item<float>(), 1.0f, 1e-4);
  EXPECT_TRUE((share.slice(0, 1) <= share.slice(0, 0, -1)).all().item<bool>());
  EXPECT_GT(share[0].item<float>(), 0.5f);  // the brightness shift
  // Fewer components keep the leading ones.
  const MorphableModel three = MorphableModel::fit(set, 3);
  EXPECT_EQ(three.components(), 3);
  EXPECT_TRUE(torch::allclose(three.explained_variance(), share.slice(0, 0, 3), 1e-5, 1e-7));
}

TEST(Morphable, SamplingIsSeeded) {
  const MorphableModel model = MorphableModel::fit(morphable_test_set(), 0);
  const torch::Tensor samples = model.sample(4, 7);
  ASSERT_EQ(samples.sizes(), (std::vector<int64_t>{4, 3, 8, 16}));
  EXPECT_GE(samples.min().item<float>(), 0.0f);
  EXPECT_LE(samples.max().item<float>(), 1.0f);
  EXPECT_TRUE(torch::equal(samples, model.sample(4, 7)));
  EXPECT_FALSE(torch::allclose(samples, model.sample(4, 8)));
  // Sample i does not depend on how many were asked for (up to the rounding of another batch size).
  EXPECT_TRUE(torch::equal(model.sample_coefficients(2, 7), model.sample_coefficients(4, 7).slice(0, 0, 2)));
  EXPECT_TRUE(torch::allclose(samples.slice(0, 0, 2), model.sample(2, 7), 0, 1e-6));
}

TEST(Morphable, SampledCoefficientsSpreadLikeTheModel) {
  const MorphableModel model = MorphableModel::fit(morphable_test_set(), 0);
  const int count = 8000;
  const torch::Tensor coefficients = model.sample_coefficients(count, 1);
  // The standard error of a standard deviation from n draws is sigma / sqrt(2 n): 0.8 % here.
  const torch::Tensor ratio = coefficients.std(0) / model.stddevs();
  EXPECT_LT((ratio - 1).abs().max().item<float>(), 0.04f) << ratio;
  const torch::Tensor mean = coefficients.mean(0) / model.stddevs();  // standard error 1 / sqrt(n)
  EXPECT_LT(mean.abs().max().item<float>(), 4.0f / std::sqrt(static_cast<float>(count))) << mean;
}

TEST(Morphable, InterpolationRunsBetweenTheTwoTextures) {
  const TextureSet set = morphable_test_set();
  const MorphableModel model = MorphableModel::fit(set, 0);
  const torch::Tensor path = model.interpolate(set.images[2], set.images[5], 5);
  ASSERT_EQ(path.sizes(), (std::vector<int64_t>{5, 3, 8, 16}));
  EXPECT_LT((path[0] - set.images[2]).abs().max().item<float>(), 1e-4f);
  EXPECT_LT((path[4] - set.images[5]).abs().max().item<float>(), 1e-4f);
  // Linear in coefficients, and no clamping is reached here: the midpoint is the mean of the ends.
  EXPECT_LT((path[2] - (set.images[2] + set.images[5]) / 2).abs().max().item<float>(), 1e-4f);
  EXPECT_NE(morphable_test_error([&] { model.interpolate(set.images[2], set.images[5], 1); }).find("at least 2 steps"),
            std::string::npos);
}

TEST(Morphable, FitRefusesWhatItCannotModel) {
  TextureSet set = morphable_test_set();
  EXPECT_NE(morphable_test_error([&] { MorphableModel::fit(set, 12); }).find("at most N - 1 = 11"), std::string::npos);
  set.charts = 3;
  EXPECT_NE(morphable_test_error([&] { MorphableModel::fit(set, 0); }).find("do not hold 3 charts of 8 px"),
            std::string::npos);
  set.charts = 2;
  set.images = set.images.slice(0, 0, 1);
  EXPECT_NE(morphable_test_error([&] { MorphableModel::fit(set, 0); }).find("at least 2"), std::string::npos);
  const MorphableModel model = MorphableModel::fit(morphable_test_set(), 0);
  EXPECT_NE(morphable_test_error([&] { model.encode(torch::zeros({1, 3, 8, 8})); }).find("not [B, 3, 8, 16]"),
            std::string::npos);
}

TEST(Morphable, SaveLoadRoundTrip) {
  test::ScratchDir scratch;
  const MorphableModel model = MorphableModel::fit(morphable_test_set(), 5);
  const fs::path file = scratch / "models" / "linear.pt";
  model.save(file);
  const std::unique_ptr<MorphableModel> loaded = MorphableModel::load(file);
  EXPECT_EQ(loaded->components(), 5);
  EXPECT_EQ(loaded->charts(), 2);
  EXPECT_EQ(loaded->chart_size(), 8);
  EXPECT_TRUE(torch::equal(loaded->mean(), model.mean()));
  EXPECT_TRUE(torch::equal(loaded->stddevs(), model.stddevs()));
  EXPECT_TRUE(torch::equal(loaded->explained_variance(), model.explained_variance()));
  EXPECT_TRUE(torch::equal(loaded->sample(3, 11), model.sample(3, 11)));
  // Written atomically: nothing but the model is left in its folder.
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch / "models"), fs::directory_iterator()), 1);
}

TEST(Morphable, DamagedOrForeignFilesAreRefusedNamingThem) {
  test::ScratchDir scratch;
  const fs::path good = scratch / "good.pt";
  MorphableModel::fit(morphable_test_set(), 0).save(good);
  const std::string bytes = test::read_file(good);

  const fs::path garbage = scratch / "garbage.pt";
  test::write_file(garbage, "not a model at all");
  const fs::path truncated = scratch / "truncated.pt";
  test::write_file(truncated, bytes.substr(0, bytes.size() / 2));
  const fs::path missing = scratch / "missing.pt";
  for (const fs::path& file : {garbage, truncated, missing}) {
    const std::string message = morphable_test_error([&] { MorphableModel::load(file); });
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
  }

  const fs::path foreign = scratch / "generator.pt";
  torch::serialize::OutputArchive archive;
  archive.write("kind", c10::IValue(std::string("generator")));
  archive.save_to(foreign.string());
  const std::string message = morphable_test_error([&] { MorphableModel::load(foreign); });
  EXPECT_EQ(message, foreign.string() + ": a \"generator\" model, not a linear morphable one");
}

}  // namespace
}  // namespace auvnet::synth
