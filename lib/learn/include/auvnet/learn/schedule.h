#pragma once
// The multi-stage schedule (paper Sec. 3.2): per stage its epochs and loss weights.
#include <vector>

#include "auvnet/learn/losses.h"

namespace auvnet::learn {

struct Stage {
  int epochs = 1;
  LossWeights weights;
  // "Set w_p to 0 after E epochs in the first stage": the prior's epochs, -1 for the whole stage.
  int prior_epochs = -1;
  // The share of the generators' frequency bands open at the end of the stage (0 to 1), reached
  // evenly over its epochs from the previous stage's share (the first stage holds its own).
  // Moot without ModelOptions::generator_octaves.
  double bands = 1;
};

struct Schedule {
  std::vector<Stage> stages;

  int total_epochs() const;
  int stage_of(int epoch) const;               // 0-based stage of a 0-based epoch
  LossWeights weights_at(int epoch) const;     // with w_p zeroed past the stage's prior epochs
  double bands_at(int epoch) const;            // the share of the bands open during `epoch` (Stage::bands)
  // Every stage's epochs (and prior epochs) times f, rounded, at least 1.
  Schedule scaled(double f) const;
  // Every stage's prior lengthened to at least `min_steps` steps of `steps_per_epoch` (and the
  // stage to at least its prior), so a short or scaled-down schedule still splits the charts.
  Schedule with_min_prior_steps(int min_steps, int steps_per_epoch) const;
  // Whether `epoch` (0-based) is the last of its stage.
  bool ends_stage(int epoch) const;
  void validate() const;                        // throws LearnError
};

}  // namespace auvnet::learn
