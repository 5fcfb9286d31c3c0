#pragma once
// The networks of textured single-view reconstruction (supplementary Fig. 5): an image encoder in
// the form of ResNet-18 (He et al. 2016) that predicts a shape code and a texture code, a CNN
// decoder from the texture code to the aligned chart images (RGB + alpha per chart), and an
// implicit decoder in the form of IM-Net (Chen & Zhang 2019) from the shape code to occupancy.
// The shape code is the trained run's own z, so the run's UV mapper and masker take it as is.
#include <string>
#include <vector>

#include <torch/torch.h>

namespace auvnet::svr {

struct SvrLayout {
  int image_size = 128;                               // input views are image_size^2 RGB
  std::vector<int> encoder_widths = {32, 64, 128, 256};  // ResNet-18's four stages (paper: 64 .. 512)
  int shape_code = 256;                               // the run's z width
  int texture_code = 256;
  int charts = 2;                                     // the run's charts
  int chart_size = 64;                                // predicted chart images (paper: 512), 4 * 2^k
  int decoder_channels = 256;                         // at 4 x 4; halved per doubling, at least 16
  std::vector<int> implicit_widths = {256, 256, 128}; // IM-Net's hidden layers (paper: 1024 .. 128)
};

// The two layouts of auv-svr train --preset: "cpu" (the defaults above, for this kind of
// machine) and "paper" (ResNet-18's widths, 512^2 chart images, IM-Net's decoder). Charts and code
// widths come from the run and are set by the caller. Throws SvrError for another name.
SvrLayout svr_preset(const std::string& name);

// Throws SvrError naming the first size that cannot be built.
void check_layout(const SvrLayout& layout);

// images [B, 3, S, S] in [0, 1] -> {shape code [B, shape_code] in (0, 1) like the run's z (a
// sigmoid), texture code [B, texture_code]}.
struct ImageEncoderImpl : torch::nn::Module {
  explicit ImageEncoderImpl(const SvrLayout& layout);
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& images);

  torch::nn::Sequential body;  // stem, four stages of two residual blocks, global average
  torch::nn::Linear shape_head{nullptr}, texture_head{nullptr};
};
TORCH_MODULE(ImageEncoder);

// texture code [B, texture_code] -> chart images [B, charts * 4, chart_size, chart_size] in
// [0, 1]: chart K's RGB + alpha in channels 4K .. 4K + 3. A linear layer to a 4 x 4 map, then per
// doubling nearest upsampling + 3x3 convolution + batch norm + leaky ReLU, then a 3x3 convolution
// to the output and a sigmoid.
struct TextureDecoderImpl : torch::nn::Module {
  explicit TextureDecoderImpl(const SvrLayout& layout);
  torch::Tensor forward(const torch::Tensor& code);

  int start_channels;
  torch::nn::Linear start{nullptr};
  torch::nn::Sequential body;
};
TORCH_MODULE(TextureDecoder);

// shape code [B, shape_code], points [B, P, 3] in the unit cube -> occupancy [B, P]: an MLP over
// [point, code] with leaky ReLU 0.02 and IM-Net's "leaky clamp" of the output to [0, 1] (slope
// 0.01 outside), which keeps a gradient for points predicted past either end.
struct ImplicitDecoderImpl : torch::nn::Module {
  explicit ImplicitDecoderImpl(const SvrLayout& layout);
  torch::Tensor forward(const torch::Tensor& code, const torch::Tensor& points);

  torch::nn::Sequential mlp;
};
TORCH_MODULE(ImplicitDecoder);

}  // namespace auvnet::svr
