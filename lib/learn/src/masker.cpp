#include "auvnet/learn/masker.h"

namespace auvnet::learn {

MaskerImpl::MaskerImpl(const ModelOptions& options) : kind(options.masker) {
  const bool chair = kind == MaskerKind::chair;
  const int outputs = chair ? 4 : kind == MaskerKind::softmax ? options.charts() : 1;
  // The chair masker does not see the normal: it predicts one, to be compared with the true one.
  mlp = register_module("mlp", ConditionedMlp(chair ? 3 : 6, options.shape_code, options.masker_width,
                                              options.masker_layers, outputs));
  // A zero last bias starts every mask at one half, or 1 / K (the reference's initialisation).
  torch::NoGradGuard no_grad;
  mlp->out->bias.zero_();
}

torch::Tensor MaskerImpl::forward(const torch::Tensor& points, const torch::Tensor& normals, const torch::Tensor& z) {
  if (kind == MaskerKind::two_charts) {
    const torch::Tensor m = torch::sigmoid(mlp->forward(torch::cat({points, normals}, 1), z));
    return torch::cat({m, 1 - m}, 1);
  }
  if (kind == MaskerKind::softmax) return torch::softmax(mlp->forward(torch::cat({points, normals}, 1), z), 1);
  const torch::Tensor out = mlp->forward(points, z);
  const torch::Tensor by_normal = torch::sigmoid((out.slice(1, 0, 3) * normals).sum(1, true));
  const torch::Tensor by_mask = torch::sigmoid(out.slice(1, 3, 4));
  return torch::cat({by_normal * by_mask, (1 - by_normal) * by_mask, by_normal * (1 - by_mask),
                     (1 - by_normal) * (1 - by_mask)},
                    1);
}

}  // namespace auvnet::learn
