#pragma once
// The points of one training step. The smoothness loss needs pairs of neighbours, so the batch is
// laid out as [a slice of the shape's points | neighbours of the slice's first `anchors` points],
// the neighbours drawn from the lists stored in the dataset: no distance matrix is ever built.
#include <cstdint>
#include <torch/torch.h>

#include "auvnet/learn/training_shape.h"

namespace auvnet::learn {

struct BatchOptions {
  int points = 16384;              // N, the step's points (the reference's 16,384)
  int anchors = 2048;              // M, the points whose neighbourhoods the smoothness loss sees
  int neighbours_per_anchor = 4;   // neighbours drawn per anchor from its stored list
};

struct Batch {
  torch::Tensor indices;         // [N] int64 into the shape's points
  int64_t anchors = 0;           // the first `anchors` indices are the anchors
  int64_t neighbour_start = 0;   // anchor a's j-th neighbour is at neighbour_start + a * per_anchor + j
  int64_t per_anchor = 0;
  torch::Tensor neighbour_valid; // [anchors, per_anchor] float: 0 where an anchor has fewer neighbours
  torch::Tensor anchor_weight;   // [anchors] float: neighbour count / P (see losses.h)
};

// Draws a step's batch, deterministically from `seed`. The slice is contiguous, as in the
// reference: the stored points are in random order, so any slice is a uniform sample.
// Throws LearnError when the shape has fewer points than the batch needs.
Batch sample_batch(const TrainingShape& shape, const BatchOptions& options, std::uint64_t seed);

}  // namespace auvnet::learn
