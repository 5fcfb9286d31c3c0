#include "generator_network.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "auvnet/synth/error.h"

namespace F = torch::nn::functional;

namespace auvnet::synth {

namespace {

// Leaky ReLU times sqrt(2): keeps the signal's magnitude through each layer with He init.
torch::Tensor gennet_lrelu(const torch::Tensor& x) { return F::leaky_relu(x, F::LeakyReLUFuncOptions().negative_slope(0.2)) * std::sqrt(2.0); }

torch::Tensor gennet_upsample(const torch::Tensor& x) {
  return F::interpolate(x, F::InterpolateFuncOptions()
                               .size(std::vector<int64_t>{x.size(2) * 2, x.size(3) * 2})
                               .mode(torch::kBilinear)
                               .align_corners(false));
}

}  // namespace

int NetworkLayout::blocks() const {
  int blocks = 0;
  for (int side = 4; side < chart_size; side *= 2) ++blocks;
  return blocks;
}

int NetworkLayout::width_at(int chart_side) const {
  // Wide at coarse resolutions where layers are cheap, narrow where pixels are many: the
  // compute per block stays about level (StyleGAN's channel_base / resolution rule).
  return std::max(8, std::min(channels, channels * 16 / chart_side));
}

void check_layout(const NetworkLayout& layout) {
  const auto fail = [](const std::string& why) { throw SynthError("generator layout: " + why); };
  if (layout.latent <= 0 || layout.channels <= 0 || layout.mapping_layers <= 0) {
    fail("latent, channels and mapping layers must be positive");
  }
  if (layout.rows <= 0 || layout.cols <= 0) fail("the chart grid must have at least one row and column");
  if (layout.chart_size < 4 || (4 << layout.blocks()) != layout.chart_size) {
    fail("the chart size must be 4 times a power of two (8, 16, 32, 64, 128, ...), not " +
         std::to_string(layout.chart_size));
  }
}

EqualLinearImpl::EqualLinearImpl(int in, int out, double bias_init, double lr_mul, bool activate)
    : weight_gain_(lr_mul / std::sqrt(static_cast<double>(in))), lr_mul_(lr_mul), activate_(activate) {
  weight_ = register_parameter("weight", torch::randn({out, in}) / lr_mul);
  bias_ = register_parameter("bias", torch::full({out}, bias_init / lr_mul));
}

torch::Tensor EqualLinearImpl::forward(const torch::Tensor& x) const {
  const torch::Tensor y = F::linear(x, weight_ * weight_gain_, bias_ * lr_mul_);
  return activate_ ? gennet_lrelu(y) : y;
}

EqualConvImpl::EqualConvImpl(int in, int out, int kernel, bool bias, bool activate)
    : gain_(1.0 / std::sqrt(static_cast<double>(in * kernel * kernel))), padding_(kernel / 2), activate_(activate) {
  weight_ = register_parameter("weight", torch::randn({out, in, kernel, kernel}));
  if (bias) bias_ = register_parameter("bias", torch::zeros({out}));
}

torch::Tensor EqualConvImpl::forward(const torch::Tensor& x) const {
  auto options = F::Conv2dFuncOptions().padding(padding_);
  if (bias_.defined()) options.bias(bias_);
  const torch::Tensor y = F::conv2d(x, weight_ * gain_, options);
  return activate_ ? gennet_lrelu(y) : y;
}

ModulatedConvImpl::ModulatedConvImpl(int in, int out, int kernel, int latent, bool demodulate)
    : gain_(1.0 / std::sqrt(static_cast<double>(in * kernel * kernel))), padding_(kernel / 2), demodulate_(demodulate) {
  // Styles start at 1 (bias 1): the untrained layer is an ordinary convolution.
  affine_ = register_module("affine", EqualLinear(latent, in, 1.0, 1.0, false));
  weight_ = register_parameter("weight", torch::randn({out, in, kernel, kernel}));
}

torch::Tensor ModulatedConvImpl::forward(const torch::Tensor& x, const torch::Tensor& w) const {
  const torch::Tensor styles = affine_->forward(w);  // [N, in]
  const torch::Tensor weight = weight_ * gain_;
  torch::Tensor y = F::conv2d(x * styles.unsqueeze(2).unsqueeze(3), weight, F::Conv2dFuncOptions().padding(padding_));
  if (!demodulate_) return y;
  // Each output's expected standard deviation for unit-variance inputs: sqrt(sum_i,k (s_i w_oik)^2).
  const torch::Tensor demodulation = torch::rsqrt(torch::matmul(styles.square(), weight.square().sum({2, 3}).t()) + 1e-8);
  return y * demodulation.unsqueeze(2).unsqueeze(3);
}

MappingNetworkImpl::MappingNetworkImpl(int latent, int layers) {
  for (int l = 0; l < layers; ++l) {
    layers_.push_back(register_module("fc" + std::to_string(l), EqualLinear(latent, latent, 0.0, 0.01, true)));
  }
}

torch::Tensor MappingNetworkImpl::forward(const torch::Tensor& z) const {
  torch::Tensor x = z * torch::rsqrt(z.square().mean(1, true) + 1e-8);
  for (const EqualLinear& layer : layers_) x = layer->forward(x);
  return x;
}

StyleLayerImpl::StyleLayerImpl(int in, int out, int latent, bool upsample) : upsample_(upsample) {
  conv_ = register_module("conv", ModulatedConv(in, out, 3, latent, true));
  // Noise starts switched off; the network turns up what it finds useful (fine grain, paint flakes).
  noise_strength_ = register_parameter("noise_strength", torch::zeros({1}));
  bias_ = register_parameter("bias", torch::zeros({out}));
}

torch::Tensor StyleLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& w, const torch::Tensor& noise) const {
  torch::Tensor y = conv_->forward(upsample_ ? gennet_upsample(x) : x, w);
  if (noise.defined()) y = y + noise * noise_strength_;
  return gennet_lrelu(y + bias_.view({1, -1, 1, 1}));
}

SynthesisNetworkImpl::SynthesisNetworkImpl(const NetworkLayout& layout) : layout_(layout) {
  check_layout(layout);
  const int base = layout.width_at(4);
  // One 4 x 4 constant per chart of the grid: the image's aspect is there from the first layer.
  constant_ = register_parameter("constant", torch::randn({1, base, 4 * layout.rows, 4 * layout.cols}));
  const auto add_rgb = [&](int in) {
    const size_t k = to_rgb_.size();
    to_rgb_.push_back(register_module("to_rgb" + std::to_string(k), ModulatedConv(in, 3, 1, layout.latent, false)));
    rgb_bias_.push_back(register_parameter("rgb_bias" + std::to_string(k), torch::zeros({3})));
  };
  layers_.push_back(register_module("layer0", StyleLayer(base, base, layout.latent, false)));
  add_rgb(base);
  for (int b = 1, side = 8; b <= layout.blocks(); ++b, side *= 2) {
    const int in = layout.width_at(side / 2), out = layout.width_at(side);
    layers_.push_back(register_module("layer" + std::to_string(2 * b - 1), StyleLayer(in, out, layout.latent, true)));
    layers_.push_back(register_module("layer" + std::to_string(2 * b), StyleLayer(out, out, layout.latent, false)));
    add_rgb(out);
  }
}

std::vector<std::vector<int64_t>> SynthesisNetworkImpl::noise_sizes() const {
  std::vector<std::vector<int64_t>> sizes{{4 * layout_.rows, 4 * layout_.cols}};
  for (int b = 1, side = 8; b <= layout_.blocks(); ++b, side *= 2) {
    sizes.push_back({side * layout_.rows, side * layout_.cols});
    sizes.push_back({side * layout_.rows, side * layout_.cols});
  }
  return sizes;
}

torch::Tensor SynthesisNetworkImpl::forward(const torch::Tensor& w, const std::vector<torch::Tensor>& noise) const {
  TORCH_CHECK(noise.empty() || noise.size() == layers_.size(), "synthesis: ", layers_.size(), " noise images expected");
  const auto noise_at = [&](size_t i) { return noise.empty() ? torch::Tensor() : noise[i]; };
  const auto rgb = [&](size_t k, const torch::Tensor& x) { return to_rgb_[k]->forward(x, w) + rgb_bias_[k].view({1, 3, 1, 1}); };
  torch::Tensor x = layers_[0]->forward(constant_.expand({w.size(0), -1, -1, -1}), w, noise_at(0));
  torch::Tensor image = rgb(0, x);
  for (size_t b = 1; b < to_rgb_.size(); ++b) {
    x = layers_[2 * b - 1]->forward(x, w, noise_at(2 * b - 1));
    x = layers_[2 * b]->forward(x, w, noise_at(2 * b));
    // Skip architecture: each resolution adds its detail to the upsampled coarser image.
    image = gennet_upsample(image) + rgb(b, x);
  }
  return image;
}

GeneratorNetworkImpl::GeneratorNetworkImpl(const NetworkLayout& layout) : layout_(layout) {
  check_layout(layout);
  mapping_ = register_module("mapping", MappingNetwork(layout.latent, layout.mapping_layers));
  synthesis_ = register_module("synthesis", SynthesisNetwork(layout));
  mean_w_ = register_buffer("mean_w", torch::zeros({layout.latent}));
}

torch::Tensor GeneratorNetworkImpl::map(const torch::Tensor& z, double psi) const {
  const torch::Tensor w = mapping_->forward(z);
  return psi == 1.0 ? w : mean_w_ + psi * (w - mean_w_);
}

torch::Tensor GeneratorNetworkImpl::synthesize(const torch::Tensor& w, const std::vector<torch::Tensor>& noise) const {
  return synthesis_->forward(w, noise);
}

std::vector<torch::Tensor> GeneratorNetworkImpl::draw_noise(int count, at::Generator& generator, torch::Device device) const {
  std::vector<torch::Tensor> noise;
  for (const std::vector<int64_t>& size : synthesis_->noise_sizes()) {
    noise.push_back(torch::randn({count, 1, size[0], size[1]}, generator, torch::kFloat32).to(device));
  }
  return noise;
}

void GeneratorNetworkImpl::track_mean_w(const torch::Tensor& w, double beta) {
  const torch::NoGradGuard no_grad;
  mean_w_.copy_(w.detach().mean(0).lerp(mean_w_, beta));
}

DiscriminatorBlockImpl::DiscriminatorBlockImpl(int in, int out) {
  conv0_ = register_module("conv0", EqualConv(in, in, 3, true, true));
  conv1_ = register_module("conv1", EqualConv(in, out, 3, true, true));
  skip_ = register_module("skip", EqualConv(in, out, 1, false, false));
}

torch::Tensor DiscriminatorBlockImpl::forward(const torch::Tensor& x) const {
  const torch::Tensor skip = skip_->forward(F::avg_pool2d(x, F::AvgPool2dFuncOptions(2)));
  const torch::Tensor y = F::avg_pool2d(conv1_->forward(conv0_->forward(x)), F::AvgPool2dFuncOptions(2));
  return (y + skip) * std::sqrt(0.5);  // the sum of two unit-variance paths, back to unit variance
}

DiscriminatorNetworkImpl::DiscriminatorNetworkImpl(const NetworkLayout& layout) {
  check_layout(layout);
  from_rgb_ = register_module("from_rgb", EqualConv(3, layout.width_at(layout.chart_size), 1, true, true));
  for (int side = layout.chart_size; side > 4; side /= 2) {
    blocks_.push_back(register_module("block" + std::to_string(blocks_.size()),
                                      DiscriminatorBlock(layout.width_at(side), layout.width_at(side / 2))));
  }
  const int base = layout.width_at(4);
  final_conv_ = register_module("final_conv", EqualConv(base + 1, base, 3, true, true));
  fc_ = register_module("fc", EqualLinear(base * 16 * layout.rows * layout.cols, base, 0.0, 1.0, true));
  out_ = register_module("out", EqualLinear(base, 1, 0.0, 1.0, false));
}

torch::Tensor DiscriminatorNetworkImpl::forward(const torch::Tensor& images) const {
  torch::Tensor x = from_rgb_->forward(images);
  for (const DiscriminatorBlock& block : blocks_) x = block->forward(x);
  x = final_conv_->forward(append_minibatch_stddev(x));
  return out_->forward(fc_->forward(x.flatten(1)));
}

torch::Tensor append_minibatch_stddev(const torch::Tensor& x) {
  const int64_t n = x.size(0);
  int64_t group = std::min<int64_t>(4, n);
  while (n % group != 0) --group;
  // Sample i's group is {i mod (n / group) + k n / group}: the view puts group members on dim 0.
  torch::Tensor y = x.view({group, n / group, x.size(1), x.size(2), x.size(3)});
  y = torch::sqrt((y - y.mean(0)).square().mean(0) + 1e-8).mean({1, 2, 3});  // [n / group]
  y = y.view({-1, 1, 1, 1}).repeat({group, 1, x.size(2), x.size(3)});
  return torch::cat({x, y}, 1);
}

void copy_generator(const GeneratorNetwork& from, GeneratorNetwork& to) {
  const torch::NoGradGuard no_grad;
  const std::vector<torch::Tensor> source = from->parameters(), target = to->parameters();
  for (size_t i = 0; i < source.size(); ++i) target[i].copy_(source[i]);
  const std::vector<torch::Tensor> source_buffers = from->buffers(), target_buffers = to->buffers();
  for (size_t i = 0; i < source_buffers.size(); ++i) target_buffers[i].copy_(source_buffers[i]);
}

}  // namespace auvnet::synth
