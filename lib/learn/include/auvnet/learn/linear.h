#pragma once
// y = x W^T + b, the product every MLP of the model is made of, computed by whichever of
// LibTorch's kernels is fastest for it. On a CPU an fp32 torch::nn::Linear goes to the system
// BLAS (libblas.so.3), which may not know the processor (OpenBLAS 0.3.21 takes a Sapphire Rapids
// guest for a Prescott and runs sgemm at a fifth of the AVX-512 speed); the same product as a
// 1x1 convolution over a channels-last view goes to oneDNN, which picks its kernels from the
// instruction set itself. The view costs no copy: [P, C] row-major is [1, C, P, 1] channels-last.
#include <torch/torch.h>

namespace auvnet::learn {

// x [P, in] -> [P, out] with layer's weight [out, in] and bias [out] (or none); gradients reach
// x, weight and bias as through layer.forward(x). Uses the convolution on CPU fp32 inputs of at
// least kMinConvolutionRows rows, layer.forward otherwise (reduced precision, CUDA, few rows).
torch::Tensor linear(const torch::Tensor& x, torch::nn::LinearImpl& layer);

// The convolution route alone, for tests that compare it with torch::nn::Linear.
torch::Tensor linear_by_convolution(const torch::Tensor& x, const torch::Tensor& weight, const torch::Tensor& bias);

// Below this many rows oneDNN's setup costs more than the BLAS call.
constexpr int64_t kMinConvolutionRows = 512;

}  // namespace auvnet::learn
