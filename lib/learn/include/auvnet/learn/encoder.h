#pragma once
// Encoder (Fig. 4, left): a 3D CNN over the 5-channel colored voxel grid -> the shape code z and
// the basis coefficients of every generator.
#include <torch/torch.h>

#include "auvnet/learn/model_options.h"

namespace auvnet::learn {

struct EncoderImpl : torch::nn::Module {
  // Conv3d (kernel 4, stride 2, pad 1, no bias) + InstanceNorm + LeakyReLU per entry of
  // encoder_channels, then a convolution down to 1^3 with encoder_features channels, then two
  // 1x1x1 heads: z (sigmoid) and the coefficients.
  explicit EncoderImpl(const ModelOptions& options);

  // voxels [B, 5, R, R, R] -> {z [B, shape_code], coefficients [B, coefficient_count]}
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& voxels);

  torch::nn::Sequential body;
  torch::nn::Conv3d code_head{nullptr}, coefficient_head{nullptr};
};
TORCH_MODULE(Encoder);

}  // namespace auvnet::learn
