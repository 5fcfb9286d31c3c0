#pragma once
// Masker (Fig. 4): cuts the surface into charts, one soft mask per chart (rows sum to one).
#include <torch/torch.h>

#include "auvnet/learn/mlp.h"
#include "auvnet/learn/model_options.h"

namespace auvnet::learn {

struct MaskerImpl : torch::nn::Module {
  explicit MaskerImpl(const ModelOptions& options);

  // points [P, 3], unit normals [P, 3], z [shape_code] -> masks [P, charts].
  // Two charts: m = sigmoid(MLP([xyz, normal, z])), masks = [m, 1 - m].
  // Chair (four charts, supplementary Sec. 2.6): the MLP sees [xyz, z] and predicts a normal
  // n_pred and a mask logit; m_n = sigmoid(n_pred . n), m_p = sigmoid(logit), and the charts are
  // a = m_n m_p, b = (1 - m_n) m_p, c = m_n (1 - m_p), d = (1 - m_n)(1 - m_p), in that column
  // order (the order of the shapenet-chairs prior's targets).
  // Softmax (K charts): masks = softmax(MLP([xyz, normal, z])), one logit per chart.
  torch::Tensor forward(const torch::Tensor& points, const torch::Tensor& normals, const torch::Tensor& z);

  MaskerKind kind;
  ConditionedMlp mlp{nullptr};
};
TORCH_MODULE(Masker);

}  // namespace auvnet::learn
