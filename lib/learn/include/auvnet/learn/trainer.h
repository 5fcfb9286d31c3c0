#pragma once
// The training loop: Adam over the stage schedule, one shape per step as in the paper (or the mean
// gradient of several: shapes_per_step, and over the ranks of a DataParallel group), and
// checkpoints from which training resumes exactly (same parameters as an uninterrupted run).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <torch/torch.h>
#include <vector>

#include "auvnet/learn/auv_net.h"
#include "auvnet/learn/batch.h"
#include "auvnet/learn/data_parallel.h"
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
  // Shapes whose gradients are averaged into one Adam step, per rank (gradient accumulation). A
  // step of N ranks with K each sees N * K shapes, exactly what one process with N * K sees; an
  // epoch has ceil(shapes / (N * K)) steps.
  int shapes_per_step = 1;
};

// Means over one epoch's steps of the unweighted terms, and of the weighted total.
struct EpochReport {
  int epoch = 0;  // 0-based
  int stage = 0;  // 0-based
  LossWeights weights;
  double color = 0, normal = 0, xyz = 0, smooth = 0, prior = 0, fold = 0, total = 0;
  double seconds = 0;
  double sync_seconds = 0;  // of `seconds`, in the all-reduce of a data-parallel fit (this rank's wait included)
};

struct TrainCallbacks {
  std::function<void(int step, int steps)> on_step;     // after every step of the epoch
  std::function<void(const EpochReport&)> on_epoch;     // after every complete epoch
  std::function<bool()> should_stop;                    // asked between steps
};

// Shapes per Adam step over all ranks of `parallel` (none: one process): its world size times
// shapes_per_step.
inline int shapes_per_update(int shapes_per_step, const DataParallel* parallel) {
  return shapes_per_step * (parallel ? parallel->world_size() : 1);
}
// Adam steps in an epoch of `shapes` shapes at `shapes_per_update` a step (the last may have fewer).
inline int steps_per_epoch(int shapes, int shapes_per_update) { return (shapes + shapes_per_update - 1) / shapes_per_update; }

class Trainer {
 public:
  // The model's initial parameters come from options.seed; every later random choice (shape order,
  // batches) from options.seed and the position in training, so none of it needs saving.
  // On the CPU, a program that trains should first call use_caching_cpu_allocator()
  // (cpu_allocator.h): a step runs 12 to 18 % faster with it (docs/results.md). The trainer leaves
  // that process-wide choice to the program (auv-fit, auv-transfer --fit and the benchmarks make it).
  // With `parallel`, this is one rank of a data-parallel group: every rank must construct its
  // Trainer with the same options and shapes; the parameters are taken from rank 0.
  Trainer(const ModelOptions& model, const TrainingOptions& options, Schedule schedule,
          std::vector<TrainingShape> shapes, torch::Device device, std::shared_ptr<DataParallel> parallel = nullptr);

  // One Adam step on one shape (without the colour term when it is untextured); returns the
  // terms (before the step). Throws LearnError, the weights untouched, when the loss is NaN or
  // infinite.
  LossTerms step(const TrainingShape& shape, const LossWeights& weights, std::uint64_t seed);

  // Trains from the current position until the schedule ends (returns true) or should_stop says so
  // on any rank (returns false on every rank, the position kept, mid-epoch if need be). Throws
  // LearnError, the weights untouched by that step, when a loss on any rank is not finite.
  bool train(const TrainCallbacks& callbacks);

  // Writes model, optimiser, position and `metadata` to `file` atomically (temporary + rename).
  void save(const std::filesystem::path& file, const std::map<std::string, std::string>& metadata = {}) const;
  // Restores what save() wrote; returns its metadata. Throws LearnError naming the file when it
  // cannot be read, fails its members' checksums (damaged), was made for other shapes, or stopped
  // inside an epoch with another number of shapes per step (world size times shapes_per_step:
  // its position would mean other shapes). In a group every rank loads the same file and takes
  // rank 0's parameters.
  std::map<std::string, std::string> load(const std::filesystem::path& file);
  // Takes only the model parameters of a checkpoint written by save(), from any run of the same
  // model options (the starting point of a fit of new shapes). Throws LearnError naming the file.
  void load_model(const std::filesystem::path& file);

  int epoch() const { return epoch_; }                  // the next epoch to train (0-based)
  int step_in_epoch() const { return step_; }
  int steps_per_epoch() const;
  // Shapes per Adam step over all ranks: world size times shapes_per_step.
  int shapes_per_update() const;
  bool writes_files() const { return !parallel_ || parallel_->rank() == 0; }  // rank 0 (or alone)
  bool finished() const { return epoch_ >= schedule_.total_epochs(); }
  AuvNet& model() { return model_; }
  const Schedule& schedule() const { return schedule_; }
  const std::vector<TrainingShape>& shapes() const { return shapes_; }
  const TrainingOptions& options() const { return options_; }

 private:
  std::vector<size_t> shape_order(int epoch) const;
  EpochReport finish_epoch();
  // The loss of one shape of a step, its gradient times `scale` added to the parameters' (unless
  // it is not finite). Returns the terms and the weighted total.
  std::pair<LossTerms, torch::Tensor> accumulate(const TrainingShape& shape, const LossWeights& weights,
                                                 std::uint64_t seed, double scale);
  // One Adam step over this rank's share of the epoch's positions [begin, end) of `order`; adds
  // the terms over every rank's shapes to sums_.
  void group_step(const std::vector<size_t>& order, int begin, int end, const LossWeights& weights);
  std::vector<torch::Tensor> trained_parameters() const;
  std::string not_finite(const TrainingShape& shape, const LossTerms& terms, const torch::Tensor& total) const;

  TrainingOptions options_;
  Schedule schedule_;
  std::vector<TrainingShape> shapes_;
  torch::Device device_;
  std::shared_ptr<DataParallel> parallel_;
  AuvNet model_{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer_;
  int epoch_ = 0;
  int step_ = 0;
  // Sums over the current epoch's finished steps, all ranks' shapes: color, normal, xyz, smooth,
  // prior, fold, total; then this rank's seconds.
  torch::Tensor sums_ = torch::zeros({8}, torch::kFloat64);
  double sync_seconds_ = 0;  // this epoch's, not saved: a resumed epoch reports its own part
};

// Loads the model parameters of a checkpoint written by Trainer::save into `model` (in place, so
// parameters keep their requires_grad); returns the checkpoint's complete epochs. Throws
// LearnError naming the file when it is absent, damaged (checksums) or holds no model of these
// options.
int load_model_parameters(AuvNet& model, const std::filesystem::path& file, torch::Device device);

}  // namespace auvnet::learn
