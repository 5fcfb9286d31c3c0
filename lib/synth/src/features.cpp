#include "auvnet/synth/features.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "auvnet/common/random.h"
#include "auvnet/synth/error.h"

namespace auvnet::synth {

namespace {

// He-uniform weights [out, in, 3, 3] from the seeded generator: uniform in [-a, a] with
// a = sqrt(6 / fan_in) has variance 2 / fan_in. Uniform (not normal) draws need no log or cosine,
// whose last bits differ between maths libraries, so the weights are the same everywhere.
torch::Tensor features_random_conv(Random& random, int in, int out) {
  const double bound = std::sqrt(6.0 / (in * 9));
  torch::Tensor weight = torch::empty({out, in, 3, 3}, torch::kFloat32);
  float* data = weight.data_ptr<float>();
  for (std::int64_t i = 0; i < weight.numel(); ++i)
    data[i] = static_cast<float>(bound * (2.0 * random.uniform() - 1.0));
  return weight;
}

}  // namespace

FeatureExtractor::FeatureExtractor(std::uint64_t seed, torch::Device device) : device_(device) {
  Random random(seed);
  int in = 3;
  for (int out : kFeatureChannels) {
    weights_.push_back(features_random_conv(random, in, out).to(device_));
    in = out;
  }
}

torch::Tensor FeatureExtractor::forward(torch::Tensor x) const {
  namespace F = torch::nn::functional;
  if (x.size(2) != kFeatureImageSize || x.size(3) != kFeatureImageSize)
    x = F::interpolate(x, F::InterpolateFuncOptions()
                              .size(std::vector<std::int64_t>{kFeatureImageSize, kFeatureImageSize})
                              .mode(torch::kBilinear)
                              .align_corners(false)
                              .antialias(true));
  x = x * 2.0 - 1.0;  // centred: the network has no biases to shift it
  for (std::size_t stage = 0; stage < weights_.size(); ++stage) {
    if (stage > 0) x = torch::max_pool2d(x, 2);
    x = torch::relu(torch::conv2d(x, weights_[stage], {}, 1, 1));
  }
  const std::int64_t n = x.size(0);
  return torch::cat({x.mean({2, 3}), torch::adaptive_avg_pool2d(x, {2, 2}).reshape({n, -1})}, 1);
}

torch::Tensor FeatureExtractor::extract(const torch::Tensor& images, int batch_size) const {
  if (images.dim() != 4 || images.size(1) != 3)
    throw SynthError("features: images must be [N, 3, H, W], got " + std::to_string(images.dim()) +
                     " dimensions" + (images.dim() >= 2 ? " with " + std::to_string(images.size(1)) + " channels" : ""));
  if (images.size(0) == 0 || images.size(2) == 0 || images.size(3) == 0)
    throw SynthError("features: no images (an empty batch or an image of no pixels)");
  if (!images.is_floating_point())
    throw SynthError("features: images must be floating point in [0, 1], not 8-bit or integer");
  if (batch_size < 1) throw SynthError("features: batch size must be at least 1, got " + std::to_string(batch_size));
  // A small tolerance for interpolation overshoot; anything further is a caller's wrong range.
  const double low = images.min().item<double>(), high = images.max().item<double>();
  if (!std::isfinite(low) || !std::isfinite(high) || low < -1e-3 || high > 1.0 + 1e-3)
    throw SynthError("features: image values must be finite and in [0, 1], found [" + std::to_string(low) + ", " +
                     std::to_string(high) + "]");

  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> parts;
  for (std::int64_t start = 0; start < images.size(0); start += batch_size) {
    const torch::Tensor batch = images.narrow(0, start, std::min<std::int64_t>(batch_size, images.size(0) - start));
    parts.push_back(forward(batch.to(device_, torch::kFloat32)).to(torch::kCPU));
  }
  return torch::cat(parts, 0);
}

}  // namespace auvnet::synth
