#include "auvnet/learn/basis_generator.h"

#include "auvnet/learn/linear.h"

namespace auvnet::learn {

namespace {

// Layers (0-based) whose input has uv joined to it.
bool takes_uv(size_t layer) { return layer >= 1 && layer <= 3; }

constexpr size_t kLayers = 7;

}  // namespace

BasisGeneratorImpl::BasisGeneratorImpl(const GeneratorOptions& options, int inputs) : bases(options.bases) {
  const int g = options.width;
  for (size_t l = 0; l < kLayers; ++l) {
    const int in = l == 0 ? inputs : g + (takes_uv(l) ? inputs : 0);
    const int out = l + 1 == kLayers ? options.bases : g;
    layers->push_back(torch::nn::Linear(in, out));
  }
  register_module("layers", layers);
}

torch::Tensor BasisGeneratorImpl::forward(const torch::Tensor& uv) {
  torch::Tensor x = uv;
  for (size_t l = 0; l < kLayers; ++l) {
    if (takes_uv(l)) x = torch::cat({x, uv}, 1);
    x = linear(x, *layers[l]->as<torch::nn::Linear>(), l + 1 < kLayers ? Activation::leaky_relu : Activation::none);
  }
  return x;
}

torch::Tensor BasisGeneratorImpl::render(const torch::Tensor& uv, const torch::Tensor& coefficients) {
  return torch::sigmoid(torch::mm(forward(uv), coefficients.reshape({bases, 9})));
}

}  // namespace auvnet::learn
