#include "auvnet/svr/networks.h"

#include "auvnet/svr/error.h"

namespace nn = torch::nn;

namespace auvnet::svr {

SvrLayout svr_preset(const std::string& name) {
  SvrLayout layout;
  if (name == "cpu") return layout;
  if (name == "paper") {
    layout.image_size = 224;
    layout.encoder_widths = {64, 128, 256, 512};
    layout.texture_code = 512;
    layout.chart_size = 512;
    layout.decoder_channels = 512;
    layout.implicit_widths = {1024, 1024, 1024, 512, 256, 128};
    return layout;
  }
  throw SvrError("unknown SVR preset '" + name + "' (there are: cpu, paper)");
}

void check_layout(const SvrLayout& l) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw SvrError("SVR network layout: " + what);
  };
  require(l.image_size >= 32, "the image size must be at least 32 pixels");
  require(l.encoder_widths.size() == 4, "the encoder has four stages (ResNet-18)");
  for (int w : l.encoder_widths) require(w >= 1, "encoder widths must be positive");
  require(l.shape_code >= 1 && l.texture_code >= 1 && l.charts >= 1, "code widths and charts must be positive");
  int side = 4;
  while (side < l.chart_size) side *= 2;
  require(l.chart_size >= 4 && side == l.chart_size, "the chart size must be 4 * 2^k, not " + std::to_string(l.chart_size));
  require(l.decoder_channels >= 1, "the decoder's channels must be positive");
  require(!l.implicit_widths.empty(), "the implicit decoder needs a hidden layer");
  for (int w : l.implicit_widths) require(w >= 1, "implicit decoder widths must be positive");
}

namespace {

nn::Conv2d conv(int in, int out, int kernel, int stride) {
  return nn::Conv2d(nn::Conv2dOptions(in, out, kernel).stride(stride).padding(kernel / 2).bias(false));
}

// ResNet's basic block: two 3x3 convolutions and a shortcut, a 1x1 convolution where the size or
// width changes.
struct ResidualBlockImpl : nn::Module {
  ResidualBlockImpl(int in, int out, int stride)
      : conv1(register_module("conv1", conv(in, out, 3, stride))),
        norm1(register_module("norm1", nn::BatchNorm2d(out))),
        conv2(register_module("conv2", conv(out, out, 3, 1))),
        norm2(register_module("norm2", nn::BatchNorm2d(out))) {
    if (stride != 1 || in != out) {
      shortcut = register_module("shortcut", nn::Sequential(conv(in, out, 1, stride), nn::BatchNorm2d(out)));
    }
  }
  torch::Tensor forward(const torch::Tensor& x) {
    torch::Tensor y = norm2(conv2(torch::relu(norm1(conv1(x)))));
    return torch::relu(y + (shortcut.is_empty() ? x : shortcut->forward(x)));
  }
  nn::Conv2d conv1;
  nn::BatchNorm2d norm1;
  nn::Conv2d conv2;
  nn::BatchNorm2d norm2;
  nn::Sequential shortcut{nullptr};
};
TORCH_MODULE(ResidualBlock);

}  // namespace

ImageEncoderImpl::ImageEncoderImpl(const SvrLayout& layout) {
  check_layout(layout);
  const std::vector<int>& w = layout.encoder_widths;
  nn::Sequential seq(conv(3, w[0], 7, 2), nn::BatchNorm2d(w[0]), nn::ReLU(),
                     nn::MaxPool2d(nn::MaxPool2dOptions(3).stride(2).padding(1)));
  int in = w[0];
  for (size_t stage = 0; stage < w.size(); ++stage) {
    seq->push_back(ResidualBlock(in, w[stage], stage == 0 ? 1 : 2));
    seq->push_back(ResidualBlock(w[stage], w[stage], 1));
    in = w[stage];
  }
  seq->push_back(nn::AdaptiveAvgPool2d(1));
  seq->push_back(nn::Flatten());
  body = register_module("body", seq);
  shape_head = register_module("shape_head", nn::Linear(in, layout.shape_code));
  texture_head = register_module("texture_head", nn::Linear(in, layout.texture_code));
}

std::pair<torch::Tensor, torch::Tensor> ImageEncoderImpl::forward(const torch::Tensor& images) {
  // ImageNet-style centring: the inputs' [0, 1] around 0, as batch norm's first layer expects.
  const torch::Tensor features = body->forward((images - 0.5) * 2.0);
  return {torch::sigmoid(shape_head(features)), texture_head(features)};
}

TextureDecoderImpl::TextureDecoderImpl(const SvrLayout& layout) : start_channels(layout.decoder_channels) {
  check_layout(layout);
  start = register_module("start", nn::Linear(layout.texture_code, start_channels * 16));
  nn::Sequential seq;
  int channels = start_channels;
  for (int side = 4; side < layout.chart_size; side *= 2) {
    const int out = std::max(16, channels / 2);
    seq->push_back(nn::Upsample(nn::UpsampleOptions().scale_factor(std::vector<double>{2, 2}).mode(torch::kNearest)));
    seq->push_back(conv(channels, out, 3, 1));
    seq->push_back(nn::BatchNorm2d(out));
    seq->push_back(nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.2)));
    channels = out;
  }
  seq->push_back(nn::Conv2d(nn::Conv2dOptions(channels, 4 * layout.charts, 3).padding(1)));
  seq->push_back(nn::Sigmoid());
  body = register_module("body", seq);
}

torch::Tensor TextureDecoderImpl::forward(const torch::Tensor& code) {
  const torch::Tensor map = torch::leaky_relu(start(code), 0.2).view({code.size(0), start_channels, 4, 4});
  return body->forward(map);
}

ImplicitDecoderImpl::ImplicitDecoderImpl(const SvrLayout& layout) {
  check_layout(layout);
  nn::Sequential seq;
  int in = layout.shape_code + 3;
  for (int width : layout.implicit_widths) {
    seq->push_back(nn::Linear(in, width));
    seq->push_back(nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.02)));
    in = width;
  }
  seq->push_back(nn::Linear(in, 1));
  mlp = register_module("mlp", seq);
}

torch::Tensor ImplicitDecoderImpl::forward(const torch::Tensor& code, const torch::Tensor& points) {
  const torch::Tensor codes = code.unsqueeze(1).expand({code.size(0), points.size(1), code.size(1)});
  const torch::Tensor h = mlp->forward(torch::cat({points, codes}, 2)).squeeze(2);
  return torch::max(torch::min(h, h * 0.01 + 0.99), h * 0.01);
}

}  // namespace auvnet::svr
