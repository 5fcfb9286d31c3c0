#pragma once
// One shape of a dataset as the learner holds it: tensors on the training device.
#include <string>
#include <torch/torch.h>

namespace auvnet::learn {

struct TrainingShape {
  std::string name;
  torch::Tensor points;            // [P, 3] float, normalised frame
  torch::Tensor normals;           // [P, 3] float, unit
  torch::Tensor colors;            // [P, 3] float RGB in [0, 1] (alpha is not learned)
  torch::Tensor voxels;            // [5, R, R, R] float: occupancy, mean RGBA
  torch::Tensor neighbours;        // [P, K] int64: other points within sigma, -1 padded; stays on
                                   // the CPU, where the batches are drawn
  torch::Tensor neighbour_counts;  // [P] float: how many points lie within sigma in all
  torch::Tensor prior_masks;       // [P, charts] float, or undefined when the dataset has no prior
  torch::Tensor prior_uv;          // [P, 2] float, or undefined
  bool textured = true;            // false: the colours are not the shape's own (an untextured
                                   // mesh), so the trainer drops the colour loss for it

  int64_t size() const { return points.size(0); }
  // Everything but the neighbour lists moved to `device`.
  TrainingShape to(const torch::Device& device) const;
};

}  // namespace auvnet::learn
