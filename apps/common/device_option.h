#pragma once
// The --device option of the tools that run LibTorch models (auv-fit, auv-synth).
#include <torch/torch.h>

#include <stdexcept>
#include <string>

namespace auvnet::apps {

// "cpu", "cuda" or "cuda:N" as a device; throws std::runtime_error with what to do otherwise.
inline torch::Device parse_device(const std::string& name) {
  if (name == "cpu") return torch::kCPU;
  if (name.rfind("cuda", 0) == 0) {
    if (!torch::cuda::is_available()) {
      throw std::runtime_error("--device " + name + ": this LibTorch has no usable CUDA (Debian's is CPU-only; build "
                               "against a CUDA LibTorch with -DTorch_DIR=...)");
    }
    return torch::Device(name);
  }
  throw std::runtime_error("--device " + name + ": expected cpu, cuda or cuda:N");
}

}  // namespace auvnet::apps
