#pragma once
// A training run on disk, what auv-fit does:
//   RUN/run.json        dataset, preset name, seed, epochs scale
//   RUN/preset.toml     the preset's text, so a run can always be resumed and read back
//   RUN/checkpoint.pt   model, optimiser, position (seed, epoch, step: every random draw is derived
//                       from them) and the preset's text (written atomically)
//   RUN/losses.jsonl    one line per epoch: every loss term, the weights, seconds
//   RUN/previews/       epoch-NNNN-chart-K.png (preview.h)
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <torch/torch.h>

#include "auvnet/learn/data_parallel.h"
#include "auvnet/learn/trainer.h"

namespace auvnet::learn {

struct FitOptions {
  std::filesystem::path dataset;  // on resume, empty means the run's own dataset
  std::filesystem::path run;
  std::string preset;             // name or .toml; on resume, empty means the run's copy
  double epochs_scale = 1.0;      // ignored on resume (the run's is kept)
  std::uint64_t seed = 0;         // ignored on resume
  int min_prior_steps = -1;       // >= 0: instead of the preset's [training] min_prior_steps; ignored on resume
  bool resume = false;
  torch::Device device = torch::kCPU;
  int preview_shapes = 4;         // the first shapes of the dataset, shown in every preview
  int shapes_per_step = 1;        // TrainingOptions::shapes_per_step, per rank
  // One rank of a data-parallel fit (world_size > 1): every rank runs fit() with the same options;
  // rank 0 alone writes the run folder (which the others read on resume, so it must be on a file
  // system they all see), the others print nothing but errors.
  std::optional<ProcessGroupOptions> group;
};

struct FitCallbacks {
  std::function<void(const std::string&)> message;
  std::function<void(int epoch, int epochs, int step, int steps)> on_step;
  std::function<void(const EpochReport&)> on_epoch;  // after the epoch's log line and previews
  std::function<bool()> should_stop;
};

enum class FitResult { finished, stopped };

// Trains (or, with resume, continues) a run. Stopping (on any rank) writes a checkpoint first. Throws
// LearnError for a bad dataset, preset or run folder (e.g. a new run into a folder that holds
// one), naming it; nothing already written is damaged.
FitResult fit(const FitOptions& options, const FitCallbacks& callbacks);

// The run's files.
std::filesystem::path checkpoint_file(const std::filesystem::path& run);
std::filesystem::path preset_copy(const std::filesystem::path& run);

}  // namespace auvnet::learn
