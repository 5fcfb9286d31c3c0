#include "auvnet/learn/chart_usage.h"

#include <cstdio>

namespace auvnet::learn {

namespace {

// Adds to `counts` how many rows of `masks` [P, K] have their largest entry in each column.
void count_argmax(const torch::Tensor& masks, std::vector<double>& counts) {
  const torch::Tensor per_chart = torch::bincount(masks.argmax(1).to(torch::kCPU), {}, masks.size(1));
  const auto c = per_chart.accessor<int64_t, 1>();
  for (int64_t k = 0; k < masks.size(1); ++k) counts[static_cast<size_t>(k)] += static_cast<double>(c[k]);
}

std::vector<double> shares(std::vector<double> counts) {
  double total = 0;
  for (double c : counts) total += c;
  for (double& c : counts) c = total > 0 ? c / total : 0;
  return counts;
}

}  // namespace

ChartUsage chart_usage(AuvNet& model, const std::vector<TrainingShape>& shapes, int64_t points_per_shape) {
  torch::NoGradGuard no_grad;
  const size_t charts = static_cast<size_t>(model->options.charts());
  std::vector<double> learned(charts, 0), prior(charts, 0);
  bool have_prior = true;
  for (const TrainingShape& shape : shapes) {
    const int64_t stride = std::max<int64_t>(1, shape.size() / points_per_shape);
    const torch::Tensor rows = torch::arange(0, shape.size(), stride, torch::TensorOptions().dtype(torch::kLong).device(shape.points.device()));
    const ShapeCode code = model->encode(shape.voxels);
    count_argmax(model->masker->forward(shape.points.index_select(0, rows), shape.normals.index_select(0, rows), code.z), learned);
    if (shape.prior_masks.defined()) count_argmax(shape.prior_masks.index_select(0, rows), prior);
    else have_prior = false;
  }
  return {shares(learned), have_prior ? shares(prior) : std::vector<double>{}};
}

std::vector<std::string> chart_usage_warnings(const ChartUsage& usage, double low, double high) {
  std::vector<std::string> warnings;
  for (size_t k = 0; k < usage.learned.size(); ++k) {
    const double share = usage.learned[k];
    const bool prior_small = !usage.prior.empty() && usage.prior[k] < low;
    if (share <= high && (share >= low || prior_small)) continue;
    char line[160];
    std::snprintf(line, sizeof line, "chart %zu holds %.1f %% of the points", k, 100 * share);
    std::string text = line;
    if (!usage.prior.empty()) {
      std::snprintf(line, sizeof line, " (the prior gave it %.1f %%)", 100 * usage.prior[k]);
      text += line;
    }
    warnings.push_back(text);
  }
  return warnings;
}

std::string format_shares(const std::vector<double>& values) {
  std::string text;
  for (double v : values) {
    char item[32];
    std::snprintf(item, sizeof item, "%s%.1f %%", text.empty() ? "" : " ", 100 * v);
    text += item;
  }
  return text;
}

}  // namespace auvnet::learn
