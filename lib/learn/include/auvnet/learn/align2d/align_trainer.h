#pragma once
// Training of the 2D alignment module: a few images per step, a random subset of each image's
// pixels, Adam; the prior loss (uv = canvas point) for the first epochs so that the basis starts
// in the canvas' orientation, scale and position, then the reconstruction MSE alone.
#include <cstdint>
#include <functional>
#include <torch/torch.h>

#include "auvnet/learn/align2d/align_net.h"

namespace auvnet::learn::align2d {

struct TrainOptions {
  int epochs = 40;
  int prior_epochs = 4;         // epochs with the prior loss
  double prior_weight = 1;      // of the prior MSE next to the reconstruction MSE
  int images_per_step = 8;
  int pixels_per_image = 1024;  // drawn uniformly from the S x S canvas
  double learning_rate = 5e-4;
  // The learning rate falls along a half cosine from learning_rate in the first epoch to 0 after
  // the last, so that the maps settle instead of jittering with the step noise; off: constant.
  bool cosine_decay = false;
  // Epochs after the prior epochs over which the generator's frequency bands open, one after the
  // other at an even pace (AlignNetOptions::octaves); 0: all open from the start.
  int band_epochs = 0;
  std::uint64_t seed = 0;

  void validate() const;  // throws LearnError

  // How far `octaves` bands are open at the start of `epoch` (0-based), in bands.
  double band_progress(int epoch, int octaves) const;

  // Adam's learning rate in `epoch` (0-based).
  double learning_rate_at(int epoch) const;
};

// Means over one epoch's steps.
struct EpochReport {
  int epoch = 0;  // 0-based
  bool prior = false;
  double band_progress = 0;  // frequency bands open (AlignNetImpl::set_band_progress)
  double learning_rate = 0;
  double mse = 0, prior_mse = 0;
  double seconds = 0;
};

struct StepLosses {
  double mse = 0, prior_mse = 0;  // before the step
};

class Trainer {
 public:
  // images [I, 1, S, S] gray in [0, 1]. The initial weights come from options.seed, and every
  // later choice (image order, pixels) from the seed and the position in training.
  Trainer(const AlignNetOptions& model, const TrainOptions& options, torch::Tensor images);

  // One Adam step on `images` [B] (indices into the training images).
  StepLosses step(const std::vector<int64_t>& images, bool prior, std::uint64_t seed);

  // One epoch over every image in a seeded order; `on_step(step, steps)` after each step.
  EpochReport train_epoch(const std::function<void(int, int)>& on_step = {});

  int epoch() const { return epoch_; }  // the next epoch (0-based)
  bool finished() const { return epoch_ >= options_.epochs; }
  AlignNet& model() { return model_; }
  const torch::Tensor& images() const { return images_; }
  const TrainOptions& options() const { return options_; }

 private:
  TrainOptions options_;
  torch::Tensor images_;
  AlignNet model_{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer_;
  int epoch_ = 0;
};

// Reconstruction PSNR in dB (peak 1) over `pixels` seeded random pixels of every image.
double reconstruction_psnr(AlignNet& net, const torch::Tensor& images, int pixels, std::uint64_t seed);

}  // namespace auvnet::learn::align2d
