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
};

struct Schedule {
  std::vector<Stage> stages;

  int total_epochs() const;
  int stage_of(int epoch) const;               // 0-based stage of a 0-based epoch
  LossWeights weights_at(int epoch) const;     // with w_p zeroed past the stage's prior epochs
  // Every stage's epochs (and prior epochs) times f, rounded, at least 1.
  Schedule scaled(double f) const;
  void validate() const;                        // throws LearnError
};

}  // namespace auvnet::learn
