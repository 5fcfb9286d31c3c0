#pragma once
// A finished (or interrupted) run read back for use: the preset's model with the checkpoint's
// parameters, ready for inference by export, evaluation and transfer.
#include <filesystem>
#include <torch/torch.h>

#include "auvnet/learn/auv_net.h"
#include "auvnet/learn/io/preset_file.h"

namespace auvnet::learn {

struct TrainedModel {
  LearnPreset preset;             // the run's copy of its preset
  std::filesystem::path dataset;  // the dataset the run was trained on (run.json)
  int epochs_done = 0;            // complete epochs in the checkpoint
  AuvNet model{nullptr};          // in eval mode
};

// Reads RUN/run.json, RUN/preset.toml and the model parameters of RUN/checkpoint.pt onto
// `device`. Throws LearnError naming the file and the problem.
TrainedModel load_trained_model(const std::filesystem::path& run, torch::Device device = torch::kCPU);

}  // namespace auvnet::learn
