#pragma once
// Fitting shapes outside a trained run's training set (the supplementary's Sec. 1.2): the new
// shapes join the run's own, duplicated, and the run's last stage goes on with the basis
// generators fixed, so the new shapes learn to index the texture basis every training shape
// already shares. The run is only read; the fit is a run folder of its own (fit.h's layout, its
// run.json naming the new dataset and the base run), which export and evaluation read like any
// run.
#include <cstdint>
#include <filesystem>
#include <torch/torch.h>

#include "auvnet/learn/io/fit.h"

namespace auvnet::learn {

struct NewShapesFitOptions {
  std::filesystem::path run;      // the trained run
  std::filesystem::path dataset;  // the new shapes, preprocessed like the run's dataset
  std::filesystem::path out;      // the fit's run folder (must not hold a run)
  int epochs = 10;                // of the run's last stage; an epoch is every shape once
  int copies = 0;                 // of each new shape per epoch; 0: together as many as the run's shapes
  bool textured = true;           // false: untextured meshes, no colour loss for them
  std::uint64_t seed = 0;
  torch::Device device = torch::kCPU;
};

// Throws LearnError naming the run, dataset or folder that cannot be used.
FitResult fit_new_shapes(const NewShapesFitOptions& options, const FitCallbacks& callbacks);

}  // namespace auvnet::learn
