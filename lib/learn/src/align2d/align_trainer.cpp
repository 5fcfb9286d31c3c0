#include "auvnet/learn/align2d/align_trainer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "auvnet/common/random.h"
#include "auvnet/common/stopwatch.h"
#include "auvnet/learn/error.h"

namespace auvnet::learn::align2d {

namespace {

// pixels_per_image seeded random pixel indices of each of `count` images: [count, pixels] int64.
torch::Tensor draw_pixels(int64_t count, int pixels, int64_t pixels_per_canvas, std::uint64_t seed) {
  Random random(seed);
  std::vector<int64_t> indices(static_cast<size_t>(count * pixels));
  for (int64_t& i : indices) i = static_cast<int64_t>(random.below(static_cast<std::uint64_t>(pixels_per_canvas)));
  return torch::tensor(indices, torch::kInt64).reshape({count, pixels});
}

struct Samples {
  torch::Tensor points;  // [B, P, 2]
  torch::Tensor gray;    // [B, P]
};

Samples gather(const torch::Tensor& images, const torch::Tensor& centres, const torch::Tensor& indices) {
  const int64_t batch = images.size(0);
  return {centres.index_select(0, indices.flatten()).reshape({batch, -1, 2}),
          images.reshape({batch, -1}).gather(1, indices)};
}

}  // namespace

void TrainOptions::validate() const {
  if (epochs < 1 || prior_epochs < 0 || images_per_step < 1 || pixels_per_image < 1 || !(learning_rate > 0) ||
      !(prior_weight >= 0) || band_epochs < 0) {
    throw LearnError("align2d training: epochs, images per step and pixels per image must be at least 1, prior "
                     "epochs, prior weight and band epochs at least 0, the learning rate above 0");
  }
}

double TrainOptions::learning_rate_at(int epoch) const {
  if (!cosine_decay) return learning_rate;
  return learning_rate * 0.5 * (1 + std::cos(M_PI * std::clamp(static_cast<double>(epoch) / epochs, 0.0, 1.0)));
}

double TrainOptions::band_progress(int epoch, int octaves) const {
  if (band_epochs == 0) return octaves;
  return octaves * std::clamp(static_cast<double>(epoch - prior_epochs) / band_epochs, 0.0, 1.0);
}

Trainer::Trainer(const AlignNetOptions& model, const TrainOptions& options, torch::Tensor images)
    : options_(options), images_(std::move(images)) {
  options_.validate();
  const int side = model.encoder.image_size;
  if (images_.dim() != 4 || images_.size(0) < 1 || images_.size(1) != 1 || images_.size(2) != side ||
      images_.size(3) != side) {
    throw LearnError("align2d training: expected images of [I, 1, " + std::to_string(side) + ", " +
                     std::to_string(side) + "]");
  }
  images_ = images_.to(torch::kFloat32).contiguous();
  torch::manual_seed(options.seed);
  model_ = AlignNet(model);
  optimizer_ = std::make_unique<torch::optim::Adam>(model_->parameters(), torch::optim::AdamOptions(options.learning_rate));
}

StepLosses Trainer::step(const std::vector<int64_t>& which, bool prior, std::uint64_t seed) {
  const int side = model_->options.encoder.image_size;
  const torch::Tensor batch = images_.index_select(0, torch::tensor(which, torch::kInt64));
  const torch::Tensor indices =
      draw_pixels(static_cast<int64_t>(which.size()), options_.pixels_per_image, int64_t{side} * side, seed);
  const Samples samples = gather(batch, pixel_centres(side), indices);
  optimizer_->zero_grad();
  const AlignOutput out = model_->forward(batch, samples.points);
  const torch::Tensor mse = (out.gray - samples.gray).square().mean();
  // The prior: uv = the canvas point, so the basis starts in the canvas' frame.
  const torch::Tensor prior_mse = (out.uv - samples.points).square().mean();
  const torch::Tensor loss = prior ? mse + options_.prior_weight * prior_mse : mse;
  loss.backward();
  optimizer_->step();
  return {mse.item<double>(), prior_mse.item<double>()};
}

EpochReport Trainer::train_epoch(const std::function<void(int, int)>& on_step) {
  if (finished()) throw LearnError("align2d training: every epoch is trained already");
  Stopwatch clock;
  const auto count = static_cast<size_t>(images_.size(0));
  std::vector<int64_t> order(count);
  std::iota(order.begin(), order.end(), int64_t{0});
  Random random(derive_seed(options_.seed, "order " + std::to_string(epoch_)));
  for (size_t i = count; i > 1; --i) std::swap(order[i - 1], order[random.below(i)]);

  const auto per_step = static_cast<size_t>(options_.images_per_step);
  const int steps = static_cast<int>((count + per_step - 1) / per_step);
  EpochReport report;
  report.epoch = epoch_;
  report.prior = epoch_ < options_.prior_epochs;
  report.band_progress = options_.band_progress(epoch_, model_->options.octaves);
  model_->set_band_progress(report.band_progress);
  report.learning_rate = options_.learning_rate_at(epoch_);
  for (torch::optim::OptimizerParamGroup& group : optimizer_->param_groups()) {
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(report.learning_rate);
  }
  for (int s = 0; s < steps; ++s) {
    const auto first = static_cast<size_t>(s) * per_step;
    const std::vector<int64_t> which(order.begin() + static_cast<std::ptrdiff_t>(first),
                                     order.begin() + static_cast<std::ptrdiff_t>(std::min(count, first + per_step)));
    const StepLosses losses =
        step(which, report.prior, derive_seed(options_.seed, "step " + std::to_string(epoch_) + "/" + std::to_string(s)));
    report.mse += losses.mse / steps;
    report.prior_mse += losses.prior_mse / steps;
    if (on_step) on_step(s + 1, steps);
  }
  report.seconds = clock.elapsed();
  ++epoch_;
  return report;
}

double reconstruction_psnr(AlignNet& net, const torch::Tensor& images, int pixels, std::uint64_t seed) {
  torch::NoGradGuard no_grad;
  const int side = static_cast<int>(images.size(2));
  const torch::Tensor centres = pixel_centres(side);
  double squared = 0;
  constexpr int64_t kBatch = 16;
  for (int64_t start = 0; start < images.size(0); start += kBatch) {
    const torch::Tensor batch = images.slice(0, start, std::min(images.size(0), start + kBatch));
    const torch::Tensor indices =
        draw_pixels(batch.size(0), pixels, int64_t{side} * side, derive_seed(seed, "psnr " + std::to_string(start)));
    const Samples samples = gather(batch, centres, indices);
    squared += (net->forward(batch, samples.points).gray - samples.gray).square().sum().item<double>();
  }
  const double mse = squared / (static_cast<double>(images.size(0)) * pixels);
  return 10 * std::log10(1 / std::max(mse, 1e-12));
}

}  // namespace auvnet::learn::align2d
