#include "auvnet/learn/align2d/image_encoder.h"

namespace auvnet::learn::align2d {

namespace nn = torch::nn;

ImageEncoderImpl::ImageEncoderImpl(const EncoderOptions& options, int coefficients) {
  int in = 1;
  for (int out : options.channels) {
    body->push_back(nn::Conv2d(nn::Conv2dOptions(in, out, 4).stride(2).padding(1).bias(false)));
    body->push_back(nn::InstanceNorm2d(nn::InstanceNorm2dOptions(out)));
    body->push_back(nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.02)));
    in = out;
  }
  // What is left of the image (4 x 4 for 128 and five halvings) collapses to 1 x 1.
  const int remaining = options.image_size >> options.channels.size();
  body->push_back(nn::Conv2d(nn::Conv2dOptions(in, options.features, remaining)));
  body->push_back(nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.02)));
  register_module("body", body);
  code_head = register_module("code_head", nn::Linear(options.features, options.shape_code));
  coefficient_head = register_module("coefficient_head", nn::Linear(options.features, coefficients));
}

std::pair<torch::Tensor, torch::Tensor> ImageEncoderImpl::forward(const torch::Tensor& images) {
  const torch::Tensor features = body->forward(images).flatten(1);
  return {torch::sigmoid(code_head->forward(features)), coefficient_head->forward(features)};
}

}  // namespace auvnet::learn::align2d
