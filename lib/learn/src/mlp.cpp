#include "auvnet/learn/mlp.h"

#include "auvnet/learn/linear.h"

namespace auvnet::learn {

ConditionedMlpImpl::ConditionedMlpImpl(int point_features, int code_features, int hidden, int layers, int out_features) {
  point_in = register_module("point_in", torch::nn::Linear(point_features, hidden));
  code_in = register_module("code_in", torch::nn::Linear(torch::nn::LinearOptions(code_features, hidden).bias(false)));
  for (int l = 1; l < layers; ++l) hidden_layers->push_back(torch::nn::Linear(hidden, hidden));
  register_module("hidden", hidden_layers);
  out = register_module("out", torch::nn::Linear(hidden, out_features));
}

torch::Tensor ConditionedMlpImpl::forward(const torch::Tensor& points, const torch::Tensor& code) {
  // The code's part of the first layer is one vector per shape: it joins the bias.
  const torch::Tensor first_bias = point_in->bias + code_in->forward(code.reshape({1, -1})).reshape({-1});
  torch::Tensor x = linear(points, point_in->weight, first_bias, Activation::leaky_relu);
  for (const auto& layer : *hidden_layers) x = linear(x, *layer->as<torch::nn::Linear>(), Activation::leaky_relu);
  return linear(x, *out);
}

}  // namespace auvnet::learn
