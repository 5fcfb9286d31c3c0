#include "auvnet/learn/training_shape.h"

namespace auvnet::learn {

TrainingShape TrainingShape::to(const torch::Device& device) const {
  auto move = [&](const torch::Tensor& t) { return t.defined() ? t.to(device) : t; };
  return {name, move(points), move(normals), move(colors), move(voxels), neighbours,
          move(neighbour_counts), move(prior_masks), move(prior_uv), textured};
}

}  // namespace auvnet::learn
