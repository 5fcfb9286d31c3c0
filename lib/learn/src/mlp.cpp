#include "auvnet/learn/mlp.h"

#include "auvnet/learn/linear.h"

namespace auvnet::learn {

torch::Tensor leaky_in_place(torch::Tensor x) { return torch::leaky_relu_(x, 0.02); }

ConditionedMlpImpl::ConditionedMlpImpl(int point_features, int code_features, int hidden, int layers, int out_features) {
  point_in = register_module("point_in", torch::nn::Linear(point_features, hidden));
  code_in = register_module("code_in", torch::nn::Linear(torch::nn::LinearOptions(code_features, hidden).bias(false)));
  for (int l = 1; l < layers; ++l) hidden_layers->push_back(torch::nn::Linear(hidden, hidden));
  register_module("hidden", hidden_layers);
  out = register_module("out", torch::nn::Linear(hidden, out_features));
}

torch::Tensor ConditionedMlpImpl::forward(const torch::Tensor& points, const torch::Tensor& code) {
  torch::Tensor x = leaky_in_place(linear(points, *point_in) + code_in->forward(code.reshape({1, -1})));
  for (const auto& layer : *hidden_layers) x = leaky_in_place(linear(x, *layer->as<torch::nn::Linear>()));
  return linear(x, *out);
}

}  // namespace auvnet::learn
