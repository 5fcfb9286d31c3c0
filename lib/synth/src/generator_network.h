#pragma once
// Private to the synthesis layer: the networks of the learned texture generator, StyleGAN2
// (Karras et al. 2020) cut down to what a small set of aligned textures and a CPU can afford.
// Generator: mapping network z -> w, then a synthesis network from a learned constant through
// modulated, demodulated 3x3 convolutions with noise inputs, doubling the resolution per block and
// summing each block's toRGB output (skip architecture). Discriminator: residual blocks halving the
// resolution, minibatch standard deviation, two fully connected layers. Every layer uses the
// equalised learning rate: weights drawn N(0, 1) and scaled by He's constant at run time.
// Images are [N, 3, H, W] in [-1, 1]; H x W is rows x cols charts of chart_size pixels each.
#include <vector>

#include <torch/torch.h>

namespace auvnet::synth {

struct NetworkLayout {
  int latent = 64;          // z and w width
  int channels = 64;        // feature maps up to 16 px per chart; halved per doubling above
  int mapping_layers = 4;
  int rows = 1, cols = 1;   // the chart grid of one image
  int chart_size = 64;      // 4 * 2^k pixels

  int blocks() const;                   // upsampling blocks after the 4 x 4 (per chart) constant
  int width_at(int chart_side) const;   // feature maps at `chart_side` pixels per chart
  int height() const { return rows * chart_size; }
  int width() const { return cols * chart_size; }
};

// Throws SynthError when the layout cannot be built (chart_size not 4 * 2^k, sizes not positive).
void check_layout(const NetworkLayout& layout);

// y = x W^T c + b with c = lr_mul / sqrt(in); weights stored divided by lr_mul, so the mapping
// network (lr_mul 0.01) learns 100 times slower than its Adam step suggests, as in StyleGAN.
class EqualLinearImpl : public torch::nn::Module {
 public:
  EqualLinearImpl(int in, int out, double bias_init, double lr_mul, bool activate);
  torch::Tensor forward(const torch::Tensor& x) const;

 private:
  torch::Tensor weight_, bias_;
  double weight_gain_, lr_mul_;
  bool activate_;
};
TORCH_MODULE(EqualLinear);

// A k x k convolution, weights scaled by 1 / sqrt(in k k); optional bias and leaky ReLU.
class EqualConvImpl : public torch::nn::Module {
 public:
  EqualConvImpl(int in, int out, int kernel, bool bias, bool activate);
  torch::Tensor forward(const torch::Tensor& x) const;

 private:
  torch::Tensor weight_, bias_;
  double gain_;
  int padding_;
  bool activate_;
};
TORCH_MODULE(EqualConv);

// A k x k convolution whose input channels are scaled by a style (an affine map of w), and whose
// output channels are optionally demodulated back to unit variance. Computed as scale, shared
// convolution, rescale: the same as StyleGAN2's per-sample weights, and a plain batched
// convolution where grouped ones are slow (CPU).
class ModulatedConvImpl : public torch::nn::Module {
 public:
  ModulatedConvImpl(int in, int out, int kernel, int latent, bool demodulate);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& w) const;

 private:
  EqualLinear affine_{nullptr};
  torch::Tensor weight_;
  double gain_;
  int padding_;
  bool demodulate_;
};
TORCH_MODULE(ModulatedConv);

// z [N, latent] -> w [N, latent]: z normalised to unit mean square, then leaky-ReLU layers.
class MappingNetworkImpl : public torch::nn::Module {
 public:
  MappingNetworkImpl(int latent, int layers);
  torch::Tensor forward(const torch::Tensor& z) const;

 private:
  std::vector<EqualLinear> layers_;
};
TORCH_MODULE(MappingNetwork);

// One style layer: (bilinear upsampling by 2,) modulated 3x3 convolution, per-pixel noise with a
// learned strength, bias, leaky ReLU.
class StyleLayerImpl : public torch::nn::Module {
 public:
  StyleLayerImpl(int in, int out, int latent, bool upsample);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& w, const torch::Tensor& noise) const;

 private:
  ModulatedConv conv_{nullptr};
  torch::Tensor noise_strength_, bias_;
  bool upsample_;
};
TORCH_MODULE(StyleLayer);

// w [N, latent] and one noise image per style layer -> images [N, 3, H, W].
class SynthesisNetworkImpl : public torch::nn::Module {
 public:
  explicit SynthesisNetworkImpl(const NetworkLayout& layout);
  // `noise[i]` is [N or 1, 1, h_i, w_i] (noise_sizes); an empty list means no noise.
  torch::Tensor forward(const torch::Tensor& w, const std::vector<torch::Tensor>& noise) const;
  // [h, w] of each style layer's noise image, in the order forward() takes them.
  std::vector<std::vector<int64_t>> noise_sizes() const;

 private:
  NetworkLayout layout_;
  torch::Tensor constant_;
  std::vector<StyleLayer> layers_;
  std::vector<ModulatedConv> to_rgb_;
  std::vector<torch::Tensor> rgb_bias_;
};
TORCH_MODULE(SynthesisNetwork);

class GeneratorNetworkImpl : public torch::nn::Module {
 public:
  explicit GeneratorNetworkImpl(const NetworkLayout& layout);
  // z [N, latent] -> w, pulled towards the running mean w by truncation psi (1: none).
  torch::Tensor map(const torch::Tensor& z, double psi) const;
  torch::Tensor synthesize(const torch::Tensor& w, const std::vector<torch::Tensor>& noise) const;
  // Noise images for `count` samples drawn from `generator` (CPU, so that a seed gives the same
  // noise on every device), moved to `device`.
  std::vector<torch::Tensor> draw_noise(int count, at::Generator& generator, torch::Device device) const;
  // Moves the running mean of w towards this batch's mean: w_avg = mean + beta (w_avg - mean).
  void track_mean_w(const torch::Tensor& w, double beta);
  const torch::Tensor& mean_w() const { return mean_w_; }
  const NetworkLayout& layout() const { return layout_; }

 private:
  NetworkLayout layout_;
  MappingNetwork mapping_{nullptr};
  SynthesisNetwork synthesis_{nullptr};
  torch::Tensor mean_w_;
};
TORCH_MODULE(GeneratorNetwork);

// Residual block: two 3x3 convolutions then 2x average pooling, beside a pooled 1x1 skip.
class DiscriminatorBlockImpl : public torch::nn::Module {
 public:
  DiscriminatorBlockImpl(int in, int out);
  torch::Tensor forward(const torch::Tensor& x) const;

 private:
  EqualConv conv0_{nullptr}, conv1_{nullptr}, skip_{nullptr};
};
TORCH_MODULE(DiscriminatorBlock);

// images [N, 3, H, W] -> logits [N, 1] (real > 0).
class DiscriminatorNetworkImpl : public torch::nn::Module {
 public:
  explicit DiscriminatorNetworkImpl(const NetworkLayout& layout);
  torch::Tensor forward(const torch::Tensor& images) const;

 private:
  EqualConv from_rgb_{nullptr}, final_conv_{nullptr};
  std::vector<DiscriminatorBlock> blocks_;
  EqualLinear fc_{nullptr}, out_{nullptr};
};
TORCH_MODULE(DiscriminatorNetwork);

// Appends to [N, C, h, w] one channel: the standard deviation over groups of up to 4 samples,
// averaged over features and pixels (StyleGAN's minibatch stddev), so the discriminator sees
// how varied a batch is and can punish a generator that collapses onto a few textures.
torch::Tensor append_minibatch_stddev(const torch::Tensor& x);

// Copies every parameter and buffer of `from` into `to` (same layout), outside autograd.
void copy_generator(const GeneratorNetwork& from, GeneratorNetwork& to);

}  // namespace auvnet::synth
