#pragma once
// The training loop: one shape per step, Adam, the stage schedule, and checkpoints from which
// training resumes exactly (same parameters as an uninterrupted run).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <torch/torch.h>
#include <vector>

#include "auvnet/learn/auv_net.h"
#include "auvnet/learn/batch.h"
#include "auvnet/learn/precision.h"
#include "auvnet/learn/schedule.h"
#include "auvnet/learn/training_shape.h"

namespace auvnet::learn {

struct TrainingOptions {
  double learning_rate = 2e-5;
  BatchOptions batch;
  int checkpoint_every = 5;  // epochs
  std::uint64_t seed = 0;
  Precision precision = Precision::fp32;  // of the products; parameters and losses stay fp32
  // Keep the basis generators as they are (fitting new shapes to a trained run's texture basis).
  bool freeze_generators = false;
  // The prior needs this many steps to split the charts, however few the shapes or short the run
  // (Schedule::with_min_prior_steps); fewer left a chart empty in a quick fit of 5 cars.
  int min_prior_steps = 200;
};

// Means over one epoch's steps of the unweighted terms, and of the weighted total.
struct EpochReport {
  int epoch = 0;  // 0-based
  int stage = 0;  // 0-based
  LossWeights weights;
  double color = 0, normal = 0, xyz = 0, smooth = 0, prior = 0, fold = 0, total = 0;
  double seconds = 0;
};

struct TrainCallbacks {
  std::function<void(int step, int steps)> on_step;     // after every step of the epoch
  std::function<void(const EpochReport&)> on_epoch;     // after every complete epoch
  std::function<bool()> should_stop;                    // asked between steps
};

class Trainer {
 public:
  // The model's initial parameters come from options.seed; every later random choice (shape order,
  // batches) from options.seed and the position in training, so none of it needs saving.
  // On the CPU, a program that trains should first call use_caching_cpu_allocator()
  // (cpu_allocator.h): a step runs 12 to 18 % faster with it (docs/results.md). The trainer leaves
  // that process-wide choice to the program (auv-fit, auv-transfer --fit and the benchmarks make it).
  Trainer(const ModelOptions& model, const TrainingOptions& options, Schedule schedule,
          std::vector<TrainingShape> shapes, torch::Device device);

  // One Adam step on one shape (without the colour term when it is untextured); returns the
  // terms (before the step). Throws LearnError, the weights untouched, when the loss is NaN or
  // infinite.
  LossTerms step(const TrainingShape& shape, const LossWeights& weights, std::uint64_t seed);

  // Trains from the current position until the schedule ends (returns true) or should_stop says so
  // (returns false, the position kept, mid-epoch if need be).
  bool train(const TrainCallbacks& callbacks);

  // Writes model, optimiser, position and `metadata` to `file` atomically (temporary + rename).
  void save(const std::filesystem::path& file, const std::map<std::string, std::string>& metadata = {}) const;
  // Restores what save() wrote; returns its metadata. Throws LearnError naming the file when it
  // cannot be read, fails its members' checksums (damaged) or was made for other shapes.
  std::map<std::string, std::string> load(const std::filesystem::path& file);
  // Takes only the model parameters of a checkpoint written by save(), from any run of the same
  // model options (the starting point of a fit of new shapes). Throws LearnError naming the file.
  void load_model(const std::filesystem::path& file);

  int epoch() const { return epoch_; }                  // the next epoch to train (0-based)
  int step_in_epoch() const { return step_; }
  bool finished() const { return epoch_ >= schedule_.total_epochs(); }
  AuvNet& model() { return model_; }
  const Schedule& schedule() const { return schedule_; }
  const std::vector<TrainingShape>& shapes() const { return shapes_; }
  const TrainingOptions& options() const { return options_; }

 private:
  std::vector<size_t> shape_order(int epoch) const;
  EpochReport finish_epoch();

  TrainingOptions options_;
  Schedule schedule_;
  std::vector<TrainingShape> shapes_;
  torch::Device device_;
  AuvNet model_{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer_;
  int epoch_ = 0;
  int step_ = 0;
  // Sums over the current epoch's finished steps: color, normal, xyz, smooth, prior, fold, total, seconds.
  torch::Tensor sums_ = torch::zeros({8}, torch::kFloat64);
};

// Loads the model parameters of a checkpoint written by Trainer::save into `model` (in place, so
// parameters keep their requires_grad); returns the checkpoint's complete epochs. Throws
// LearnError naming the file when it is absent, damaged (checksums) or holds no model of these
// options.
int load_model_parameters(AuvNet& model, const std::filesystem::path& file, torch::Device device);

}  // namespace auvnet::learn
