#pragma once
// UV mapper (Fig. 4): [xyz, z] -> uv, one for all charts, so that neighbouring charts share their
// boundary in the texture images (the paper's seam argument).
#include <torch/torch.h>

#include "auvnet/learn/mlp.h"
#include "auvnet/learn/model_options.h"

namespace auvnet::learn {

struct UvMapperImpl : torch::nn::Module {
  explicit UvMapperImpl(const ModelOptions& options);
  // points [P, 3], z [shape_code] -> uv [P, 2] (no output activation)
  torch::Tensor forward(const torch::Tensor& points, const torch::Tensor& z);
  ConditionedMlp mlp{nullptr};
};
TORCH_MODULE(UvMapper);

}  // namespace auvnet::learn
