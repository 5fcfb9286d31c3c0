#pragma once
// The learned texture generator (paper Sec. 4.3: aligned textures make an ordinary 2D generative
// model work): a small StyleGAN2 (mapping network, modulated convolutions with noise, skip
// toRGB; residual discriminator with minibatch stddev) trained with the non-saturating logistic
// loss, lazy R1 on reals and differentiable augmentation (DiffAugment), the last because a
// texture set holds tens of shapes, not the tens of thousands a GAN otherwise needs. Samples come
// from an exponential moving average of the generator's weights, which is steadier than the
// generator itself at any one step.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include <torch/torch.h>

#include "auvnet/synth/texture_model.h"
#include "auvnet/synth/texture_set.h"

namespace auvnet::synth {

// Defaults fit a 2-core CPU at 64 px per chart; raise channels (256 or more), latent (512) and
// batch (32) with --device cuda.
struct GeneratorOptions {
  int steps = 2000;              // discriminator + generator updates
  int batch = 8;                 // images per update
  double learning_rate = 0.0025; // Adam, both networks
  double r1_gamma = 0.5;         // R1 weight; small images and few of them need little
  int r1_every = 16;             // lazy regularisation: R1 every this many steps, scaled up to match
  bool augment = true;           // DiffAugment on everything the discriminator sees
  int latent = 64;               // z and w width
  int channels = 64;             // feature maps up to 16 px per chart, halved per doubling above
  int mapping_layers = 4;        // fully connected layers z -> w
  double ema_half_life = 2000;   // images after which the sampling copy forgets half the past
  double truncation_psi = 1.0;   // sample(): pull w towards its mean (< 1: safer, less varied)
  int projection_steps = 300;    // interpolate(): Adam steps fitting w to each end texture
  std::uint64_t seed = 0;        // weights, batches, noise, augmentation
  torch::Device device = torch::kCPU;
};

// One step's report to train()'s callback.
struct GeneratorProgress {
  int step = 0;                   // 1-based, out of `steps`
  int steps = 0;
  double generator_loss = 0;      // softplus(-D(G(z)))
  double discriminator_loss = 0;  // softplus(D(G(z))) + softplus(-D(x))
  double r1 = 0;                  // mean squared gradient norm on reals; 0 on steps without R1
  double seconds = 0;             // this step's time
};

class GeneratorModel : public TextureModel {
 public:
  // Trains on `set` (images [N, 3, H, W] in [0, 1], chart_size 4 * 2^k, 8 or more). Calls
  // `on_step` after every step. Throws SynthError on an unusable set or options, or when the
  // losses stop being finite.
  static std::unique_ptr<GeneratorModel> train(const TextureSet& set, const GeneratorOptions& options,
                                               const std::function<void(const GeneratorProgress&)>& on_step = {});
  // Reads a file written by save() onto `device`. Throws SynthError naming the file when it is
  // missing, damaged (its weights are checksummed) or not a generator.
  static std::unique_ptr<GeneratorModel> load(const std::filesystem::path& file, torch::Device device = torch::kCPU);

  ~GeneratorModel() override;
  std::string kind() const override { return "generator"; }
  int charts() const override { return charts_; }
  int chart_size() const override;
  // From the averaged generator, with options().truncation_psi; seeded noise inputs too.
  torch::Tensor sample(int count, std::uint64_t seed) const override;
  // Fits one w to each end (Adam on the pixels' mean squared error from the mean w, noise fixed
  // from the model's seed), then renders points evenly spaced on the line between them in W.
  torch::Tensor interpolate(const torch::Tensor& from, const torch::Tensor& to, int steps) const override;
  void save(const std::filesystem::path& file) const override;

  const GeneratorOptions& options() const { return options_; }
  // The w [1, latent] whose rendering is closest to `texture` [3, H, W] in [0, 1].
  torch::Tensor project(const torch::Tensor& texture) const;
  // Renders w [N, latent] with the fixed noise of interpolate(): [N, 3, H, W] in [0, 1], on the CPU.
  torch::Tensor render(const torch::Tensor& w) const;

 private:
  struct Networks;
  GeneratorModel(const GeneratorOptions& options, int charts, std::unique_ptr<Networks> networks);

  GeneratorOptions options_;
  int charts_;
  std::unique_ptr<Networks> networks_;
};

}  // namespace auvnet::synth
