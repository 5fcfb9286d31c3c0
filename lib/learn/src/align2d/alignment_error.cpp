#include "auvnet/learn/align2d/alignment_error.h"

#include "auvnet/learn/error.h"

namespace auvnet::learn::align2d {

double alignment_error(const torch::Tensor& uv) {
  if (uv.dim() != 3 || uv.size(0) < 2 || uv.size(1) < 2 || uv.size(2) != 2) {
    throw LearnError("alignment error: expected uv of [images >= 2, points >= 2, 2], got " +
                     std::to_string(uv.dim()) + " dimensions");
  }
  const torch::Tensor x = uv.to(torch::kFloat64);
  const torch::Tensor means = x.mean(0);                                         // m(c): [C, 2]
  const torch::Tensor deviation = (x - means).square().sum(2).mean(0).sqrt();    // per c: [C]
  const double spread = (means - means.mean(0)).square().sum(1).mean().sqrt().item<double>();
  if (!(spread > 0)) throw LearnError("alignment error: the mean uv of the canonical points does not spread");
  return deviation.mean().item<double>() / spread;
}

}  // namespace auvnet::learn::align2d
