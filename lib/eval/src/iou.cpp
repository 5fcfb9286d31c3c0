#include "auvnet/eval/iou.h"

#include <cmath>
#include <string>

#include "auvnet/eval/error.h"

namespace auvnet::eval {

PartIou part_iou(const Eigen::VectorXi& truth, const Eigen::VectorXi& predicted, int parts) {
  if (truth.size() != predicted.size()) {
    throw EvalError("part_iou: " + std::to_string(truth.size()) + " true labels but " +
                    std::to_string(predicted.size()) + " predicted");
  }
  std::vector<long> intersection(static_cast<size_t>(parts), 0), in_truth(intersection), in_predicted(intersection);
  for (Eigen::Index i = 0; i < truth.size(); ++i) {
    if (truth[i] < 0) continue;
    if (truth[i] >= parts) throw EvalError("part_iou: true label " + std::to_string(truth[i]) + " out of range");
    ++in_truth[static_cast<size_t>(truth[i])];
    if (predicted[i] >= 0 && predicted[i] < parts) {
      ++in_predicted[static_cast<size_t>(predicted[i])];
      if (predicted[i] == truth[i]) ++intersection[static_cast<size_t>(truth[i])];
    }
  }
  PartIou result;
  double sum = 0;
  int present = 0;
  for (size_t p = 0; p < static_cast<size_t>(parts); ++p) {
    const long unite = in_truth[p] + in_predicted[p] - intersection[p];
    result.per_part.push_back(unite > 0 ? double(intersection[p]) / double(unite) : NAN);
    if (unite > 0) {
      sum += result.per_part.back();
      ++present;
    }
  }
  result.mean = present > 0 ? sum / present : NAN;
  return result;
}

}  // namespace auvnet::eval
