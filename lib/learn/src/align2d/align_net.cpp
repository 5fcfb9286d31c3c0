#include "auvnet/learn/align2d/align_net.h"

#include <string>

#include "auvnet/learn/frequency_encoding.h"
#include "auvnet/learn/error.h"

namespace auvnet::learn::align2d {

void AlignNetOptions::validate() const {
  const int s = encoder.image_size;
  const auto halvings = encoder.channels.size();
  if (s < 4 || halvings == 0 || halvings > 16 || (s >> halvings) < 1 || ((s >> halvings) << halvings) != s) {
    throw LearnError("align2d: an image side of " + std::to_string(s) + " cannot be halved " +
                     std::to_string(halvings) + " times by the encoder");
  }
  if (generator.bases < 1 || generator.width < 1 || uv_mapper_width < 1 || uv_mapper_layers < 1 ||
      encoder.shape_code < 1 || encoder.features < 1 || octaves < 0 || octaves > 16) {
    throw LearnError("align2d: every network size must be at least 1, the frequency bands 0 to 16");
  }
}

AlignNetImpl::AlignNetImpl(const AlignNetOptions& net_options)
    : options(net_options), band_progress_(net_options.octaves) {
  options.validate();
  encoder = register_module("encoder", ImageEncoder(options.encoder, options.generator.bases));
  uv_mapper = register_module("uv_mapper", ConditionedMlp(2, options.encoder.shape_code, options.uv_mapper_width,
                                                          options.uv_mapper_layers, 2));
  generator = register_module("generator", BasisGenerator(options.generator, encoded_size(options.octaves)));
}

torch::Tensor AlignNetImpl::basis(const torch::Tensor& uv) {
  return generator->forward(encode_frequencies(uv, options.octaves, band_progress_));
}

std::pair<torch::Tensor, torch::Tensor> AlignNetImpl::encode(const torch::Tensor& images) {
  return encoder->forward(images);
}

torch::Tensor AlignNetImpl::map(const torch::Tensor& points, const torch::Tensor& z) {
  return uv_mapper->forward(points, z);
}

AlignOutput AlignNetImpl::forward(const torch::Tensor& images, const torch::Tensor& points) {
  auto [z, coefficients] = encode(images);
  const int64_t batch = images.size(0), count = points.size(1);
  // The UV mapper takes one code per call; a call per image keeps its split first layer (the code's
  // part computed once per image).
  std::vector<torch::Tensor> uv;
  for (int64_t b = 0; b < batch; ++b) uv.push_back(map(points[b], z[b]));
  AlignOutput out;
  out.uv = torch::stack(uv);
  // One generator pass over every image's points, then each image's own coefficients.
  const torch::Tensor values = basis(out.uv.reshape({-1, 2})).reshape({batch, count, -1});
  out.gray = torch::bmm(values, coefficients.unsqueeze(2)).squeeze(2);
  return out;
}

torch::Tensor pixel_centres(int side) {
  const torch::Tensor t = (torch::arange(side, torch::kFloat32) + 0.5f) * (2.0f / static_cast<float>(side)) - 1.0f;
  const auto grid = torch::meshgrid({t, t}, "ij");  // [row][col]
  return torch::stack({grid[1].flatten(), grid[0].flatten()}, 1);
}

torch::Tensor map_points(AlignNet& net, const torch::Tensor& images, const torch::Tensor& points, int batch) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> uv;
  for (int64_t start = 0; start < images.size(0); start += batch) {
    const int64_t end = std::min<int64_t>(images.size(0), start + batch);
    const torch::Tensor z = net->encode(images.slice(0, start, end)).first;
    for (int64_t i = start; i < end; ++i) uv.push_back(net->map(points[i], z[i - start]));
  }
  return torch::stack(uv);
}

}  // namespace auvnet::learn::align2d
