#pragma once
// y = act(x W^T + b), the layer every MLP of the model is made of, computed by whichever of
// LibTorch's libraries is fastest for it. On a CPU an fp32 torch::nn::Linear goes to the system
// BLAS (libblas.so.3), which may not know the processor (OpenBLAS 0.3.21 takes a Sapphire Rapids
// guest for a Prescott unless OPENBLAS_CORETYPE is set, and runs sgemm at a sixth of the AVX-512
// speed). oneDNN, which LibTorch already loads for its convolutions, picks its kernels from the
// instruction set itself (bench/linear_routes.py): the forward pass is one oneDNN matmul with
// the bias and the LeakyReLU fused into it, the two gradient products are oneDNN sgemm calls.
#include <torch/torch.h>

namespace auvnet::learn {

enum class Activation { none, leaky_relu };

// The reference's activation everywhere: LeakyReLU with this slope.
constexpr double kLeakySlope = 0.02;

// x [P, in] -> [P, out] with weight [out, in] and bias [out] (or undefined); gradients reach x,
// weight and bias as through torch::linear and torch::leaky_relu. Uses oneDNN on CPU fp32
// matrices, torch::linear otherwise (reduced precision, CUDA, or a build without oneDNN).
torch::Tensor linear(const torch::Tensor& x, const torch::Tensor& weight, const torch::Tensor& bias,
                     Activation activation = Activation::none);
torch::Tensor linear(const torch::Tensor& x, torch::nn::LinearImpl& layer, Activation activation = Activation::none);

// Whether this build has the oneDNN route (AUVNET_LEARN_ONLY builds may lack oneDNN's headers).
bool has_onednn_linear();

// The oneDNN route alone, for tests that compare it with torch::linear: x [P, in] fp32 on the
// CPU. Throws LearnError without oneDNN.
torch::Tensor onednn_linear(const torch::Tensor& x, const torch::Tensor& weight, const torch::Tensor& bias,
                            Activation activation = Activation::none);

}  // namespace auvnet::learn
