#include "auvnet/learn/batch.h"

#include <algorithm>
#include <vector>

#include "auvnet/common/random.h"
#include "auvnet/learn/error.h"

namespace auvnet::learn {

Batch sample_batch(const TrainingShape& shape, const BatchOptions& options, std::uint64_t seed) {
  const int64_t total = shape.size();
  const int64_t n = options.points;
  const int64_t k = options.neighbours_per_anchor;
  const int64_t anchors = std::min<int64_t>(options.anchors, n / (1 + k));
  const int64_t slice = n - anchors * k;
  if (total < slice || n <= 0) {
    throw LearnError("shape '" + shape.name + "' has " + std::to_string(total) + " points; a step needs " +
                     std::to_string(slice) + " (lower points_per_step or preprocess with more points)");
  }
  Random random(seed);
  const int64_t start = static_cast<int64_t>(random.below(static_cast<std::uint64_t>(total - slice + 1)));

  const torch::Tensor lists = shape.neighbours.contiguous();  // on the CPU (training_shape.h)
  const auto listed = lists.accessor<int64_t, 2>();
  const int64_t stored = lists.size(1);
  std::vector<int64_t> indices(static_cast<size_t>(n));
  std::vector<float> valid(static_cast<size_t>(anchors * k), 0.0f);
  for (int64_t i = 0; i < slice; ++i) indices[static_cast<size_t>(i)] = start + i;
  std::vector<int64_t> candidates;
  for (int64_t a = 0; a < anchors; ++a) {
    const int64_t anchor = start + a;
    candidates.clear();
    for (int64_t c = 0; c < stored && listed[anchor][c] >= 0; ++c) candidates.push_back(listed[anchor][c]);
    for (int64_t j = 0; j < k; ++j) {
      int64_t& slot = indices[static_cast<size_t>(slice + a * k + j)];
      if (j < static_cast<int64_t>(candidates.size())) {  // partial Fisher-Yates over the list
        const auto pick = static_cast<size_t>(j) + random.below(candidates.size() - static_cast<size_t>(j));
        std::swap(candidates[static_cast<size_t>(j)], candidates[pick]);
        slot = candidates[static_cast<size_t>(j)];
        valid[static_cast<size_t>(a * k + j)] = 1.0f;
      } else {
        slot = anchor;  // no neighbour left: a zero-weight pair with itself
      }
    }
  }
  const torch::Device device = shape.points.device();
  Batch batch;
  batch.indices = torch::tensor(indices, torch::kInt64).to(device);
  batch.anchors = anchors;
  batch.neighbour_start = slice;
  batch.per_anchor = k;
  batch.neighbour_valid = torch::tensor(valid).reshape({anchors, k}).to(device);
  batch.anchor_weight = shape.neighbour_counts.slice(0, start, start + anchors) / static_cast<double>(total);
  return batch;
}

}  // namespace auvnet::learn
