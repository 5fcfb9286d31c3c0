#pragma once
// y = x W^T + b, the product every MLP of the model is made of, computed by whichever of
// LibTorch's libraries is fastest for it. On a CPU an fp32 torch::nn::Linear goes to the system
// BLAS (libblas.so.3), which may not know the processor (OpenBLAS 0.3.21 takes a Sapphire Rapids
// guest for a Prescott unless OPENBLAS_CORETYPE is set, and runs sgemm at a sixth of the AVX-512
// speed). oneDNN, which LibTorch already loads for its convolutions, picks its kernels from the
// instruction set itself; its sgemm runs the forward product and both gradient products at
// 180-200 GFLOP/s on two cores (bench/train_step), where its 1x1 convolution, used before, ran
// the two backward products at 135-145.
#include <torch/torch.h>

namespace auvnet::learn {

// x [P, in] -> [P, out] with layer's weight [out, in] and bias [out] (or none); gradients reach
// x, weight and bias as through layer.forward(x). Uses oneDNN's sgemm on CPU fp32 matrices and
// layer.forward otherwise (reduced precision, CUDA, or a build without oneDNN's headers).
torch::Tensor linear(const torch::Tensor& x, torch::nn::LinearImpl& layer);

// Whether this build has the sgemm route (AUVNET_LEARN_ONLY builds may lack oneDNN's headers).
bool has_onednn_linear();

// The sgemm route alone, for tests that compare it with torch::nn::Linear: x [P, in] fp32 on the
// CPU, weight [out, in], bias [out] or undefined. Throws LearnError without oneDNN.
torch::Tensor onednn_linear(const torch::Tensor& x, const torch::Tensor& weight, const torch::Tensor& bias);

}  // namespace auvnet::learn
