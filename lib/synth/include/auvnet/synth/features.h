#pragma once
// Image features for judging generated textures offline (no downloaded weights exist here): a
// fixed CNN with random weights, the embedding Naeem et al. 2020 ("Reliable Fidelity and Diversity
// Metrics for Generative Models") propose for data far from ImageNet, as aligned textures are.
//
// Network: images resized to kFeatureImageSize (bilinear, antialiased) and mapped to [-1, 1];
// 5 stages of conv3x3 (no bias) + ReLU with kFeatureChannels channels, 2x2 max pooling between
// stages (128 -> 8 pixels). Features of the last stage's 256 x 8 x 8 map: its global average
// (what is there) and a 2 x 2 grid of averages (where: in aligned textures the same place is the
// same part of every shape), concatenated into kFeatureDim = 256 * (1 + 4). A global max as well
// was tried on the 47 exported cars: it made upside-down textures harder to tell from real ones
// (relative to the spread of KID's subsets) and separated nothing better, so it is left out.
// Weights are He-uniform (variance 2 / fan-in, so activations keep their scale through the
// ReLUs), drawn from auvnet::Random: the same seed gives the same weights, bit for bit, on any
// machine and LibTorch version.
#include <array>
#include <cstdint>
#include <vector>

#include <torch/torch.h>

namespace auvnet::synth {

constexpr int kFeatureImageSize = 128;
constexpr std::array<int, 5> kFeatureChannels = {32, 64, 128, 256, 256};
constexpr int kFeatureDim = kFeatureChannels.back() * (1 + 4);
// The seed callers should use unless they mean to check that a result holds for other networks:
// metrics are only comparable between runs with the same seed.
constexpr std::uint64_t kDefaultFeatureSeed = 20201;

class FeatureExtractor {
 public:
  explicit FeatureExtractor(std::uint64_t seed = kDefaultFeatureSeed, torch::Device device = torch::kCPU);

  // images [N, 3, H, W] float in [0, 1], any size and device -> features [N, kFeatureDim] float32
  // on the CPU, `batch_size` images at a time on the extractor's device (memory), no gradients.
  // Throws SynthError for another shape, N = 0, or values outside [0, 1] (such as a generator's
  // [-1, 1] output) or not finite.
  torch::Tensor extract(const torch::Tensor& images, int batch_size = 32) const;

  torch::Device device() const { return device_; }

 private:
  torch::Tensor forward(torch::Tensor batch) const;

  torch::Device device_;
  std::vector<torch::Tensor> weights_;  // one [out, in, 3, 3] float32 per stage
};

}  // namespace auvnet::synth
