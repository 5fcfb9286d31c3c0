#pragma once
// What auv-synth asks of a generative model of aligned textures, whichever it is: the linear
// morphable model (morphable_model.h) or the learned generator (generator_model.h).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <torch/torch.h>

namespace auvnet::synth {

class TextureModel {
 public:
  virtual ~TextureModel() = default;
  // "linear" or "generator": the kind written into the model file.
  virtual std::string kind() const = 0;
  // The layout of its textures: charts per image and the side of one chart (texture_set.h).
  virtual int charts() const = 0;
  virtual int chart_size() const = 0;
  // `count` new textures [count, 3, H, W] in [0, 1]; the same seed gives the same textures.
  virtual torch::Tensor sample(int count, std::uint64_t seed) const = 0;
  // `steps` textures (>= 2) on the way from training texture `from` to `to` (each [3, H, W] in
  // [0, 1]), both ends included, through the model's own latent space.
  virtual torch::Tensor interpolate(const torch::Tensor& from, const torch::Tensor& to, int steps) const = 0;
  // Writes the model to `file` atomically (temporary name, then rename); throws SynthError.
  virtual void save(const std::filesystem::path& file) const = 0;
};

// Reads a model written by save(), of either kind (a generator onto `device`; the linear model
// stays on the CPU). Throws SynthError naming the file when it is missing, damaged or of an
// unknown kind.
std::unique_ptr<TextureModel> load_texture_model(const std::filesystem::path& file, torch::Device device = torch::kCPU);

}  // namespace auvnet::synth
