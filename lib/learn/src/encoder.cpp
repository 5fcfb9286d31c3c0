#include "auvnet/learn/encoder.h"

#include "auvnet/learn/mlp.h"

namespace auvnet::learn {

namespace nn = torch::nn;

EncoderImpl::EncoderImpl(const ModelOptions& options) {
  int in = 5;
  for (int out : options.encoder_channels) {
    body->push_back(nn::Conv3d(nn::Conv3dOptions(in, out, 4).stride(2).padding(1).bias(false)));
    body->push_back(nn::InstanceNorm3d(nn::InstanceNorm3dOptions(out)));
    body->push_back(nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.02)));
    in = out;
  }
  // What is left of the grid (4^3 for 64^3 and four halvings) collapses to 1^3.
  const int remaining = options.voxel_resolution >> options.encoder_channels.size();
  body->push_back(nn::Conv3d(nn::Conv3dOptions(in, options.encoder_features, remaining).bias(true)));
  body->push_back(nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.02)));
  register_module("body", body);
  code_head = register_module("code_head", nn::Conv3d(nn::Conv3dOptions(options.encoder_features, options.shape_code, 1)));
  coefficient_head = register_module(
      "coefficient_head", nn::Conv3d(nn::Conv3dOptions(options.encoder_features, options.coefficient_count(), 1)));
}

std::pair<torch::Tensor, torch::Tensor> EncoderImpl::forward(const torch::Tensor& voxels) {
  const torch::Tensor features = body->forward(voxels);
  const auto batch = voxels.size(0);
  return {torch::sigmoid(code_head->forward(features)).reshape({batch, -1}),
          coefficient_head->forward(features).reshape({batch, -1})};
}

}  // namespace auvnet::learn
