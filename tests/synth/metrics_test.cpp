// The offline metrics of generated textures: the random-weight feature extractor, KID against a
// double-loop reference, memorisation and diversity.
#include <gtest/gtest.h>

#include <ATen/CPUGeneratorImpl.h>
#include <algorithm>
#include <cmath>
#include <vector>

#include "auvnet/synth/error.h"
#include "auvnet/synth/features.h"
#include "auvnet/synth/kid.h"

namespace synth = auvnet::synth;

namespace {

// `count` small textures: a per-image colour around `mean_colour` (spread 0.1), a smooth random
// pattern and pixel noise, in [0, 1]. Different seeds give samples of the same distribution.
torch::Tensor colour_textures(int count, std::vector<double> mean_colour, std::uint64_t seed) {
  torch::Generator generator = at::detail::createCPUGenerator(seed);
  const torch::Tensor colour = torch::tensor(mean_colour).view({1, 3, 1, 1}) +
                               0.1 * (torch::rand({count, 3, 1, 1}, generator) - 0.5);
  const torch::Tensor pattern = torch::nn::functional::interpolate(
      torch::rand({count, 1, 4, 4}, generator),
      torch::nn::functional::InterpolateFuncOptions().size(std::vector<std::int64_t>{32, 32}).mode(torch::kBilinear)
          .align_corners(false));
  const torch::Tensor noise = torch::rand({count, 3, 32, 32}, generator);
  return (colour + 0.3 * (pattern - 0.5) + 0.1 * (noise - 0.5)).clamp(0, 1).to(torch::kFloat32);
}

torch::Tensor random_features(int rows, int columns, std::uint64_t seed) {
  return torch::rand({rows, columns}, at::detail::createCPUGenerator(seed), torch::kFloat64);
}

double cubic_kernel(const torch::Tensor& x, const torch::Tensor& y) {
  double dot = 0;
  for (std::int64_t k = 0; k < x.size(0); ++k) dot += x[k].item<double>() * y[k].item<double>();
  return std::pow(dot / static_cast<double>(x.size(0)) + 1.0, 3);
}

// Mean of k over pairs of rows of a and b, leaving out i = j when `distinct` (a and b the same set).
double mean_kernel(const torch::Tensor& a, const torch::Tensor& b, bool distinct) {
  double sum = 0;
  int pairs = 0;
  for (std::int64_t i = 0; i < a.size(0); ++i)
    for (std::int64_t j = 0; j < b.size(0); ++j) {
      if (distinct && i == j) continue;
      sum += cubic_kernel(a[i], b[j]);
      ++pairs;
    }
  return sum / pairs;
}

double mean_diagonal_kernel(const torch::Tensor& a) {
  double sum = 0;
  for (std::int64_t i = 0; i < a.size(0); ++i) sum += cubic_kernel(a[i], a[i]);
  return sum / static_cast<double>(a.size(0));
}

// The unbiased MMD^2 of the whole sets (Gretton et al. 2012, Eq. 3), by double loops.
double reference_mmd2(const torch::Tensor& a, const torch::Tensor& b) {
  return mean_kernel(a, a, true) + mean_kernel(b, b, true) - 2.0 * mean_kernel(a, b, false);
}

double distance(const torch::Tensor& x, const torch::Tensor& y) { return (x - y).norm().item<double>(); }

}  // namespace

TEST(Features, HaveTheDocumentedShapeAndDoNotDependOnTheBatching) {
  const synth::FeatureExtractor extractor(3);
  const torch::Tensor images = colour_textures(5, {0.4, 0.4, 0.4}, 1);
  const torch::Tensor features = extractor.extract(images, 5);
  ASSERT_EQ(features.sizes(), (torch::IntArrayRef{5, synth::kFeatureDim}));
  EXPECT_EQ(features.scalar_type(), torch::kFloat32);
  EXPECT_TRUE(features.device().is_cpu());
  EXPECT_TRUE(torch::isfinite(features).all().item<bool>());
  EXPECT_GT(features.abs().sum().item<double>(), 0.0);
  EXPECT_TRUE(torch::allclose(extractor.extract(images, 2), features, 1e-5, 1e-6));
}

TEST(Features, AreTheSameForASeedAndDifferForAnother) {
  const torch::Tensor images = colour_textures(3, {0.5, 0.3, 0.2}, 2);
  const torch::Tensor first = synth::FeatureExtractor(11).extract(images);
  EXPECT_TRUE(torch::equal(synth::FeatureExtractor(11).extract(images), first));
  const torch::Tensor other = synth::FeatureExtractor(12).extract(images);
  EXPECT_GT((other - first).abs().max().item<double>(), 0.1 * first.abs().max().item<double>());
}

TEST(Features, RefuseImagesOfTheWrongShapeOrRange) {
  const synth::FeatureExtractor extractor;
  EXPECT_THROW(extractor.extract(torch::rand({2, 1, 16, 16})), synth::SynthError);   // gray
  EXPECT_THROW(extractor.extract(torch::rand({3, 16, 16})), synth::SynthError);      // one image, unbatched
  EXPECT_THROW(extractor.extract(torch::rand({0, 3, 16, 16})), synth::SynthError);   // none
  EXPECT_THROW(extractor.extract(torch::rand({2, 3, 16, 16}) * 2 - 1), synth::SynthError);  // [-1, 1]
  EXPECT_THROW(extractor.extract(torch::full({1, 3, 16, 16}, NAN)), synth::SynthError);
  EXPECT_THROW(extractor.extract(torch::rand({2, 3, 16, 16}), 0), synth::SynthError);
}

TEST(Kid, IsNearZeroForOneDistributionAndClearlyPositiveForAnother) {
  const synth::FeatureExtractor extractor;
  const torch::Tensor grey = extractor.extract(colour_textures(16, {0.45, 0.45, 0.45}, 10));
  const torch::Tensor grey_again = extractor.extract(colour_textures(16, {0.45, 0.45, 0.45}, 20));
  const torch::Tensor red = extractor.extract(colour_textures(16, {0.7, 0.3, 0.25}, 30));
  const synth::KidOptions options{50, 12, 5};
  const synth::KidResult same = synth::kid(grey, grey_again, options);
  const synth::KidResult different = synth::kid(grey, red, options);
  EXPECT_EQ(same.subset_size, 12);
  // Measured: same -0.0010 (subset spread 0.0011), different 0.089 (spread 0.010).
  EXPECT_GT(different.mean, 5 * different.stddev);
  EXPECT_LT(std::abs(same.mean), 0.05 * different.mean);
}

TEST(Kid, EqualsTheDoubleLoopReferenceOnWholeSets) {
  const torch::Tensor a = random_features(6, 4, 1), b = random_features(6, 4, 2) + 0.3;
  const synth::KidResult result = synth::kid(a, b, {3, 100, 0});
  EXPECT_EQ(result.subset_size, 6);        // lowered to the sets' size
  EXPECT_NEAR(result.mean, reference_mmd2(a, b), 1e-12);
  EXPECT_NEAR(result.stddev, 0.0, 1e-12);  // every "subset" is the whole set
  // The same set twice: the unbiased estimate is below 0 (the biased one would be exactly 0).
  const double itself = synth::kid(a, a, {1, 6, 0}).mean;
  EXPECT_NEAR(itself, reference_mmd2(a, a), 1e-12);
  EXPECT_LT(itself, -1e-3);
}

TEST(Kid, AveragedOverSubsetsGivesTheWholeSetEstimate) {
  // The unbiased estimate on random subsets of m rows has, as its expectation, the estimate on
  // the whole sets; the biased one (keeping i = j) would be off by the kernel's diagonal excess / m.
  const torch::Tensor a = random_features(7, 3, 3), b = random_features(9, 3, 4) * 1.5;
  const int subsets = 4000, m = 3;
  const synth::KidResult result = synth::kid(a, b, {subsets, m, 42});
  ASSERT_EQ(result.subset_size, m);
  const double tolerance = 4.0 * result.stddev / std::sqrt(static_cast<double>(subsets));
  EXPECT_NEAR(result.mean, reference_mmd2(a, b), tolerance);
  const double bias = (mean_diagonal_kernel(a) - mean_kernel(a, a, true) + mean_diagonal_kernel(b) -
                       mean_kernel(b, b, true)) / m;
  EXPECT_GT(std::abs(bias), 5 * tolerance);  // so the check above can tell the two apart
  // Seeded: the same subsets again, other ones for another seed.
  EXPECT_EQ(synth::kid(a, b, {subsets, m, 42}).mean, result.mean);
  EXPECT_NE(synth::kid(a, b, {subsets, m, 43}).mean, result.mean);
}

TEST(Kid, RefusesSetsItCannotCompare) {
  const torch::Tensor a = random_features(5, 4, 1);
  EXPECT_THROW(synth::kid(a, random_features(5, 3, 2)), synth::SynthError);  // feature sizes
  EXPECT_THROW(synth::kid(a, random_features(1, 4, 2)), synth::SynthError);  // no pair in a subset
  EXPECT_THROW(synth::kid(torch::empty({0, 4}), a), synth::SynthError);
  EXPECT_THROW(synth::kid(a, torch::rand({5})), synth::SynthError);
  EXPECT_THROW(synth::kid(a, a, {0, 10, 0}), synth::SynthError);
  EXPECT_THROW(synth::kid(a, a, {10, 1, 0}), synth::SynthError);
}

TEST(Memorisation, AnExactCopyHasDistanceZeroAndTrainingTexturesSkipThemselves) {
  const torch::Tensor training = random_features(8, 5, 1);
  const torch::Tensor samples = torch::cat({training.slice(0, 3, 4), random_features(4, 5, 2)}, 0);
  const synth::Memorisation result = synth::memorisation(samples, training);
  ASSERT_EQ(result.sample_distance.size(), 5u);
  ASSERT_EQ(result.training_distance.size(), 8u);
  EXPECT_EQ(result.sample_distance[0], 0.0);
  EXPECT_EQ(result.nearest_training[0], 3);
  for (std::int64_t i = 0; i < training.size(0); ++i) {
    double nearest = INFINITY;
    for (std::int64_t j = 0; j < training.size(0); ++j)
      if (j != i) nearest = std::min(nearest, distance(training[i], training[j]));
    EXPECT_NEAR(result.training_distance[i], nearest, 1e-12);
  }
  for (std::int64_t s = 1; s < samples.size(0); ++s)
    EXPECT_NEAR(result.sample_distance[s], distance(samples[s], training[result.nearest_training[s]]), 1e-12);
  std::vector<double> sorted = result.training_distance;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_NEAR(result.training_median, 0.5 * (sorted[3] + sorted[4]), 1e-15);
  sorted = result.sample_distance;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(result.sample_median, sorted[2]);
}

TEST(Memorisation, CopiedImagesSitCloserThanTrainingTexturesToEachOther) {
  const synth::FeatureExtractor extractor;
  const torch::Tensor training = colour_textures(6, {0.4, 0.4, 0.5}, 7);
  const torch::Tensor copies = training.slice(0, 1, 4).clone();
  const synth::Memorisation result = synth::memorisation(extractor.extract(copies), extractor.extract(training));
  EXPECT_LT(result.sample_median, 1e-4 * result.training_median);
  EXPECT_EQ(result.nearest_training, (std::vector<std::int64_t>{1, 2, 3}));
}

TEST(Memorisation, RefusesEmptyOrMismatchedSets) {
  const torch::Tensor training = random_features(4, 3, 1);
  EXPECT_THROW(synth::memorisation(torch::empty({0, 3}, torch::kFloat64), training), synth::SynthError);
  EXPECT_THROW(synth::memorisation(training, training.slice(0, 0, 1)), synth::SynthError);  // no other
  EXPECT_THROW(synth::memorisation(random_features(2, 4, 2), training), synth::SynthError);
}

TEST(Diversity, IsZeroForIdenticalImagesAndTheMeanPairwiseDistanceOtherwise) {
  const synth::FeatureExtractor extractor;
  const torch::Tensor image = colour_textures(1, {0.3, 0.5, 0.3}, 8);
  const torch::Tensor same = extractor.extract(image.expand({4, 3, 32, 32}).contiguous());
  EXPECT_NEAR(synth::diversity(same), 0.0, 1e-5 * same.norm().item<double>());
  EXPECT_EQ(synth::diversity(random_features(1, 6, 1).expand({5, 6})), 0.0);

  const torch::Tensor f = random_features(6, 5, 3);
  double sum = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) sum += distance(f[i], f[j]);
  EXPECT_NEAR(synth::diversity(f), sum / 15, 1e-12);
  EXPECT_THROW(synth::diversity(f.slice(0, 0, 1)), synth::SynthError);
}
