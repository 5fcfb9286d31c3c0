#include "auvnet/learn/schedule.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "auvnet/learn/error.h"

namespace auvnet::learn {

int Schedule::total_epochs() const {
  int total = 0;
  for (const Stage& s : stages) total += s.epochs;
  return total;
}

int Schedule::stage_of(int epoch) const {
  for (size_t s = 0; s < stages.size(); ++s) {
    if (epoch < stages[s].epochs) return static_cast<int>(s);
    epoch -= stages[s].epochs;
  }
  return static_cast<int>(stages.size()) - 1;
}

LossWeights Schedule::weights_at(int epoch) const {
  for (const Stage& s : stages) {
    if (epoch < s.epochs) {
      LossWeights w = s.weights;
      if (s.prior_epochs >= 0 && epoch >= s.prior_epochs) w.prior = 0;
      return w;
    }
    epoch -= s.epochs;
  }
  throw LearnError("epoch " + std::to_string(epoch) + " is past the end of the schedule");
}

double Schedule::bands_at(int epoch) const {
  double before = stages.empty() ? 1 : stages.front().bands;
  for (const Stage& s : stages) {
    if (epoch < s.epochs) return before + (s.bands - before) * (epoch + 1) / s.epochs;
    epoch -= s.epochs;
    before = s.bands;
  }
  return before;
}

Schedule Schedule::scaled(double f) const {
  if (!(f > 0)) throw LearnError("the epochs scale must be positive");
  Schedule out = *this;
  auto scale = [f](int epochs) { return std::max(1, static_cast<int>(std::lround(epochs * f))); };
  for (Stage& s : out.stages) {
    s.epochs = scale(s.epochs);
    if (s.prior_epochs >= 0) s.prior_epochs = std::min(s.epochs, scale(s.prior_epochs));
  }
  return out;
}

Schedule Schedule::with_min_prior_steps(int min_steps, int steps_per_epoch) const {
  if (steps_per_epoch < 1) throw LearnError("the prior's minimum needs at least one step per epoch");
  const int epochs = (std::max(0, min_steps) + steps_per_epoch - 1) / steps_per_epoch;
  Schedule out = *this;
  for (Stage& s : out.stages) {
    if (s.prior_epochs < 0 || s.weights.prior <= 0 || s.prior_epochs >= epochs) continue;
    s.prior_epochs = epochs;
    s.epochs = std::max(s.epochs, epochs);
  }
  return out;
}

bool Schedule::ends_stage(int epoch) const {
  int end = 0;
  for (const Stage& s : stages) {
    end += s.epochs;
    if (epoch == end - 1) return true;
  }
  return false;
}

void Schedule::validate() const {
  if (stages.empty()) throw LearnError("the schedule needs at least one stage");
  for (size_t s = 0; s < stages.size(); ++s) {
    const Stage& st = stages[s];
    const std::string where = "stage " + std::to_string(s + 1) + ": ";
    if (st.epochs < 1) throw LearnError(where + "epochs must be at least 1");
    if (st.prior_epochs > st.epochs) throw LearnError(where + "prior_epochs exceeds the stage's epochs");
    if (!(st.bands >= 0 && st.bands <= 1)) throw LearnError(where + "bands must be 0 to 1");
    const LossWeights& w = st.weights;
    for (double v : {w.color, w.normal, w.xyz, w.smooth, w.prior, w.fold}) {
      if (!(v >= 0) || !std::isfinite(v)) throw LearnError(where + "loss weights must be finite and non-negative");
    }
  }
}

}  // namespace auvnet::learn
