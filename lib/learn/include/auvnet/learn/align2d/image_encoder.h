#pragma once
// The 2D CNN encoder of the alignment module (paper Sec. 3.1): a gray image -> the shape code z
// that conditions the UV mapper, and the coefficients of the basis images.
#include <torch/torch.h>
#include <vector>

namespace auvnet::learn::align2d {

struct EncoderOptions {
  int image_size = 128;                                // S; halved once per entry of channels
  std::vector<int> channels = {16, 32, 64, 128, 256};  // the stride-2 convolutions
  int features = 256;                                  // the last convolution, to 1 x 1
  int shape_code = 64;                                 // z
};

struct ImageEncoderImpl : torch::nn::Module {
  // Conv2d (kernel 4, stride 2, pad 1, no bias) + InstanceNorm + LeakyReLU per entry of channels,
  // then a convolution over what is left down to 1 x 1, then two linear heads: z (sigmoid) and
  // the coefficients (no activation).
  ImageEncoderImpl(const EncoderOptions& options, int coefficients);

  // images [B, 1, S, S] -> {z [B, shape_code], coefficients [B, coefficients]}
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& images);

  torch::nn::Sequential body;
  torch::nn::Linear code_head{nullptr}, coefficient_head{nullptr};
};
TORCH_MODULE(ImageEncoder);

}  // namespace auvnet::learn::align2d
