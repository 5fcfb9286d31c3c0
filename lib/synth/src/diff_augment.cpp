#include "diff_augment.h"

namespace F = torch::nn::functional;

namespace auvnet::synth {

namespace {

// One uniform number in [0, 1) per image, shaped to broadcast over [N, 3, H, W].
torch::Tensor augment_per_image(const torch::Tensor& images, at::Generator& generator) {
  return torch::rand({images.size(0), 1, 1, 1}, generator, torch::kFloat32).to(images.device());
}

torch::Tensor augment_colour(const torch::Tensor& x, at::Generator& generator) {
  torch::Tensor y = x + (augment_per_image(x, generator) - 0.5);
  const torch::Tensor grey = y.mean(1, true);
  y = (y - grey) * (augment_per_image(x, generator) * 2.0) + grey;
  const torch::Tensor mean = y.mean({1, 2, 3}, true);
  return (y - mean) * (augment_per_image(x, generator) + 0.5) + mean;
}

// Integer offsets in [-limit, limit] per image, [N, 1, 1] on the images' device.
torch::Tensor augment_offsets(const torch::Tensor& images, int64_t limit, at::Generator& generator) {
  return torch::randint(-limit, limit + 1, {images.size(0), 1, 1}, generator, torch::kLong).to(images.device());
}

torch::Tensor augment_translation(const torch::Tensor& x, at::Generator& generator) {
  const int64_t n = x.size(0), c = x.size(1), h = x.size(2), w = x.size(3);
  const torch::Tensor dy = augment_offsets(x, (h + 4) / 8, generator), dx = augment_offsets(x, (w + 4) / 8, generator);
  const auto index_options = torch::TensorOptions().dtype(torch::kLong).device(x.device());
  // Each output pixel reads the input `d` pixels back, or the one-pixel zero border around it
  // when that falls outside: a gather, whose gradient is a scatter back to the pixels read.
  const torch::Tensor ys = (torch::arange(h, index_options).view({1, h, 1}) - dy + 1).clamp(0, h + 1);
  const torch::Tensor xs = (torch::arange(w, index_options).view({1, 1, w}) - dx + 1).clamp(0, w + 1);
  const torch::Tensor index = (ys * (w + 2) + xs).view({n, 1, h * w}).expand({n, c, h * w});
  const torch::Tensor padded = F::pad(x, F::PadFuncOptions({1, 1, 1, 1})).reshape({n, c, -1});
  return padded.gather(2, index).view({n, c, h, w});
}

torch::Tensor augment_cutout(const torch::Tensor& x, at::Generator& generator) {
  const int64_t n = x.size(0), h = x.size(2), w = x.size(3), cut_h = (h + 1) / 2, cut_w = (w + 1) / 2;
  const auto index_options = torch::TensorOptions().dtype(torch::kLong).device(x.device());
  // The rectangle's centre anywhere in the image; the rectangle may hang over the edge.
  const torch::Tensor top = torch::randint(0, h, {n, 1, 1}, generator, torch::kLong).to(x.device()) - cut_h / 2;
  const torch::Tensor left = torch::randint(0, w, {n, 1, 1}, generator, torch::kLong).to(x.device()) - cut_w / 2;
  const torch::Tensor ys = torch::arange(h, index_options).view({1, h, 1});
  const torch::Tensor xs = torch::arange(w, index_options).view({1, 1, w});
  const torch::Tensor inside = (ys >= top) & (ys < top + cut_h) & (xs >= left) & (xs < left + cut_w);
  return x * inside.logical_not().unsqueeze(1).to(x.dtype());
}

}  // namespace

torch::Tensor diff_augment(const torch::Tensor& images, at::Generator& generator) {
  return augment_cutout(augment_translation(augment_colour(images, generator), generator), generator);
}

}  // namespace auvnet::synth
