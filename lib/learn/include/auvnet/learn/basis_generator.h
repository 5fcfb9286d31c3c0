#pragma once
// Basis generator (Fig. 4, right): uv -> basis values, an MLP so that gradients reach both the
// basis and the query coordinates everywhere (the paper's argument against a grid or a CNN).
#include <torch/torch.h>

#include "auvnet/learn/model_options.h"

namespace auvnet::learn {

struct BasisGeneratorImpl : torch::nn::Module {
  // uv(2) -> G -> G -> G -> G -> G -> G -> bases, LeakyReLU between, uv joined to the inputs of
  // layers 2 to 4 (the reference's skip connections). `inputs`: the width of what stands for uv,
  // 2 for uv itself, more for an encoding of it (align2d's frequency bands).
  explicit BasisGeneratorImpl(const GeneratorOptions& options, int inputs = 2);

  // uv [P, inputs] -> basis values [P, bases]
  torch::Tensor forward(const torch::Tensor& uv);

  // The generator's output for one shape: sigmoid(basis [P, bases] x coefficients [bases, 9]),
  // channels RGB, (normal + 1) / 2, xyz + 0.5.  coefficients: [bases * 9], row-major [bases, 9];
  // uv [P, inputs] as forward's.
  torch::Tensor render(const torch::Tensor& uv, const torch::Tensor& coefficients);

  int bases;
  torch::nn::ModuleList layers;
};
TORCH_MODULE(BasisGenerator);

}  // namespace auvnet::learn
