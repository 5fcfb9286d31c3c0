#pragma once
// How the masker shares a dataset's points out among the charts: the check that no chart has
// collapsed (one chart holding nearly every point leaves the others' texture images empty).
#include <string>
#include <vector>
#include <torch/torch.h>

#include "auvnet/learn/auv_net.h"
#include "auvnet/learn/training_shape.h"

namespace auvnet::learn {

struct ChartUsage {
  std::vector<double> learned;  // per chart, the share of points whose largest mask is that chart's
  std::vector<double> prior;    // the same for the prior's masks (empty when the shapes have none)
};

// Over `points_per_shape` evenly spaced stored points of every shape (no gradients, model mode
// unchanged).
ChartUsage chart_usage(AuvNet& model, const std::vector<TrainingShape>& shapes, int64_t points_per_shape = 4096);

// Every chart whose learned share is below `low` or above `high`, as one line each ("chart 1
// holds 0.3 % of the points (the prior gave it 24.1 %)"). A chart the prior itself gives less than
// `low` is not reported for being small.
std::vector<std::string> chart_usage_warnings(const ChartUsage& usage, double low = 0.05, double high = 0.95);

// "41.2 % 22.0 % 23.1 % 13.7 %": the learned shares, for a log line.
std::string format_shares(const std::vector<double>& shares);

}  // namespace auvnet::learn
