#include "auvnet/learn/auv_net.h"

#include "auvnet/learn/frequency_encoding.h"

namespace auvnet::learn {

AuvNetImpl::AuvNetImpl(const ModelOptions& model_options)
    : options(model_options), band_progress_(model_options.generator_octaves) {
  options.validate();
  encoder = register_module("encoder", Encoder(options));
  uv_mapper = register_module("uv_mapper", UvMapper(options));
  masker = register_module("masker", Masker(options));
  for (size_t k = 0; k < options.generators.size(); ++k) {
    const BasisGenerator generator(options.generators[k], encoded_size(options.generator_octaves));
    generators.push_back(register_module("generator" + std::to_string(k), generator));
  }
}

ShapeCode AuvNetImpl::encode(const torch::Tensor& voxels) {
  auto [z, coefficients] = encoder->forward(voxels.unsqueeze(0));
  return {z.squeeze(0), coefficients.squeeze(0)};
}

torch::Tensor AuvNetImpl::generator_coefficients(const ShapeCode& code, int k) const {
  int offset = 0;
  for (int j = 0; j < k; ++j) offset += options.generators[static_cast<size_t>(j)].bases * 9;
  return code.coefficients.slice(0, offset, offset + options.generators[static_cast<size_t>(k)].bases * 9);
}

AuvNetOutput AuvNetImpl::forward(const ShapeCode& code, const torch::Tensor& points, const torch::Tensor& normals) {
  AuvNetOutput out;
  out.uv = uv_mapper->forward(points, code.z);
  out.masks = masker->forward(points, normals, code.z);
  for (size_t k = 0; k < generators.size(); ++k) {
    out.channels.push_back(render_chart(static_cast<int>(k), out.uv, code));
  }
  return out;
}

torch::Tensor AuvNetImpl::render_chart(int k, const torch::Tensor& uv, const ShapeCode& code) {
  const torch::Tensor input = encode_frequencies(uv, options.generator_octaves, band_progress_);
  return generators[static_cast<size_t>(k)]->render(input, generator_coefficients(code, k));
}

}  // namespace auvnet::learn
