#pragma once
// Runs the products of a scope in reduced precision (LibTorch's autocast), restoring the previous
// state on exit. Private to lib/learn.
#include <ATen/autocast_mode.h>
#include <torch/torch.h>

#include "auvnet/learn/error.h"
#include "auvnet/learn/precision.h"

namespace auvnet::learn {

class AutocastGuard {
 public:
  AutocastGuard(Precision precision, const torch::Device& device) {
    if (precision == Precision::fp32) return;
    const torch::ScalarType type = precision == Precision::bf16 ? torch::kBFloat16 : torch::kHalf;
    cuda_ = device.is_cuda();
    if (cuda_) {
      was_enabled_ = at::autocast::is_enabled();
      was_type_ = at::autocast::get_autocast_gpu_dtype();
      at::autocast::set_autocast_gpu_dtype(type);
      at::autocast::set_enabled(true);
    } else {
      was_enabled_ = at::autocast::is_cpu_enabled();
      was_type_ = at::autocast::get_autocast_cpu_dtype();
      at::autocast::set_autocast_cpu_dtype(type);
      at::autocast::set_cpu_enabled(true);
    }
    at::autocast::increment_nesting();
    active_ = true;
  }
  ~AutocastGuard() {
    if (!active_) return;
    // The casts of the parameters are cached for the scope; dropped when the outermost one ends.
    if (at::autocast::decrement_nesting() == 0) at::autocast::clear_cache();
    if (cuda_) {
      at::autocast::set_enabled(was_enabled_);
      at::autocast::set_autocast_gpu_dtype(was_type_);
    } else {
      at::autocast::set_cpu_enabled(was_enabled_);
      at::autocast::set_autocast_cpu_dtype(was_type_);
    }
  }
  AutocastGuard(const AutocastGuard&) = delete;
  AutocastGuard& operator=(const AutocastGuard&) = delete;

  // Throws LearnError when `device` cannot run `precision` (fp16 products on a CPU).
  static void check(Precision precision, const torch::Device& device) {
    if (precision == Precision::fp16 && !device.is_cuda()) {
      throw LearnError("precision fp16 needs a CUDA device; on a CPU use bf16");
    }
  }

 private:
  bool active_ = false, cuda_ = false, was_enabled_ = false;
  torch::ScalarType was_type_ = torch::kFloat;
};

}  // namespace auvnet::learn
