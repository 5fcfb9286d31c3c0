#include "auvnet/learn/linear.h"

#include <ATen/autocast_mode.h>

namespace auvnet::learn {

torch::Tensor linear_by_convolution(const torch::Tensor& x, const torch::Tensor& weight, const torch::Tensor& bias) {
  const int64_t rows = x.size(0), in = x.size(1), out = weight.size(0);
  const torch::Tensor image = x.contiguous().view({1, rows, 1, in}).permute({0, 3, 1, 2});  // [1, in, P, 1]
  const torch::Tensor y = torch::conv2d(image, weight.view({out, in, 1, 1}), bias);          // [1, out, P, 1]
  return y.permute({0, 2, 3, 1}).reshape({rows, out});  // channels-last in, channels-last out: a view
}

torch::Tensor linear(const torch::Tensor& x, torch::nn::LinearImpl& layer) {
  // Under autocast the products run in bf16, which LibTorch already sends to oneDNN.
  const bool convolution = x.device().is_cpu() && x.scalar_type() == torch::kFloat && x.dim() == 2 &&
                           x.size(0) >= kMinConvolutionRows && !at::autocast::is_cpu_enabled();
  return convolution ? linear_by_convolution(x, layer.weight, layer.bias) : layer.forward(x);
}

}  // namespace auvnet::learn
