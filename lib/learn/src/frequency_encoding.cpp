#include "auvnet/learn/frequency_encoding.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace auvnet::learn {

torch::Tensor encode_frequencies(const torch::Tensor& uv, int octaves, double progress) {
  if (octaves == 0) return uv;
  std::vector<torch::Tensor> parts = {uv};
  for (int k = 0; k < octaves; ++k) {
    const double open = std::clamp(progress - k, 0.0, 1.0);
    const double weight = (1 - std::cos(M_PI * open)) / 2;
    const torch::Tensor angle = uv * std::ldexp(M_PI, k);
    parts.push_back(weight * torch::sin(angle));
    parts.push_back(weight * torch::cos(angle));
  }
  return torch::cat(parts, 1);
}

}  // namespace auvnet::learn
