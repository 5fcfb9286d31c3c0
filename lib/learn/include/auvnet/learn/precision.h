#pragma once
// The arithmetic of a training step's matrix products and convolutions. Parameters, the
// optimiser's state and the losses stay fp32 in every mode; bf16/fp16 run the products in that
// type (autocast), which on CPUs with AMX or AVX512-BF16 is several times faster.
#include <string>

namespace auvnet::learn {

enum class Precision {
  fp32,
  bf16,  // CPU (oneDNN) or CUDA
  fp16,  // CUDA only
};

// "fp32", "bf16", "fp16"
std::string precision_name(Precision p);
// Those names, or "auto": bf16 where this CPU has bf16 products (cpu_has_bf16), fp32 elsewhere.
// Throws LearnError naming the accepted values for anything else.
Precision parse_precision(const std::string& name);

// Whether this CPU multiplies bf16 in hardware (AVX512-BF16; the CPUs with AMX have it too). On
// one without, oneDNN emulates bf16 and a step is slower than in fp32.
bool cpu_has_bf16();

}  // namespace auvnet::learn
