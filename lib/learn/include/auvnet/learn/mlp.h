#pragma once
// A LeakyReLU MLP whose input is a per-point feature concatenated with a per-shape code. The first
// layer is split in two, W [p; z] = W_p p + W_z z, so the code's part is computed once per shape
// instead of once per point: the same function, far fewer operations when z is wide (256) and p
// narrow (3 to 6).
#include <torch/torch.h>

namespace auvnet::learn {

struct ConditionedMlpImpl : torch::nn::Module {
  // point_features -> hidden x layers -> out, with the code (code_features wide) joined at the input.
  ConditionedMlpImpl(int point_features, int code_features, int hidden, int layers, int out);

  // points [P, point_features], code [code_features] or [1, code_features] -> [P, out]
  torch::Tensor forward(const torch::Tensor& points, const torch::Tensor& code);

  torch::nn::Linear point_in{nullptr}, code_in{nullptr};
  torch::nn::ModuleList hidden_layers;
  torch::nn::Linear out{nullptr};
};
TORCH_MODULE(ConditionedMlp);

}  // namespace auvnet::learn
