#include "auvnet/learn/losses.h"

#include <array>

namespace auvnet::learn {

namespace {

// mean_i sum_k masks_ik * mean_c (chart k's channels [first, first + 3) - truth)^2
torch::Tensor masked_mse(const AuvNetOutput& out, const torch::Tensor& masks, int first, const torch::Tensor& truth) {
  torch::Tensor per_point = torch::zeros({truth.size(0)}, truth.options());
  for (size_t k = 0; k < out.channels.size(); ++k) {
    const torch::Tensor error = (out.channels[k].slice(1, first, first + 3) - truth).pow(2).mean(1);
    per_point = per_point + masks.select(1, static_cast<int64_t>(k)) * error;
  }
  return per_point.mean();
}

// The batch's rows of x [N, d] as its anchors [A, 1, d] and their neighbours [A, k, d] (batch.h).
struct Neighbourhoods {
  torch::Tensor anchors, neighbours;
};
Neighbourhoods neighbourhoods(const torch::Tensor& x, const Batch& batch) {
  const int64_t a = batch.anchors, k = batch.per_anchor;
  return {x.slice(0, 0, a).unsqueeze(1),
          x.slice(0, batch.neighbour_start, batch.neighbour_start + a * k).reshape({a, k, x.size(1)})};
}

torch::Tensor smoothness(const AuvNetOutput& out, const BatchTargets& truth, const Batch& batch) {
  if (batch.anchors == 0 || batch.per_anchor == 0) return torch::zeros({}, truth.points.options());
  auto pairs = [&](const torch::Tensor& x) {
    const Neighbourhoods n = neighbourhoods(x, batch);
    return (n.anchors - n.neighbours).norm(2, {2});  // [A, k]
  };
  const torch::Tensor difference = (pairs(truth.points) - pairs(out.uv)).abs() * batch.neighbour_valid;
  const torch::Tensor per_anchor = difference.sum(1) / batch.neighbour_valid.sum(1).clamp_min(1.0);
  return (per_anchor * batch.anchor_weight).mean();
}

torch::Tensor fold_penalty(const AuvNetOutput& out, const BatchTargets& truth, const Batch& batch, const torch::Tensor& masks) {
  const int64_t a = batch.anchors, k = batch.per_anchor;
  if (a == 0 || k < 2) return torch::zeros({}, truth.points.options());
  // Anchor a's triangles: (a, neighbour j, neighbour j + 1) for j < k - 1.
  auto corners = [&](const torch::Tensor& x) {
    const Neighbourhoods n = neighbourhoods(x, batch);
    return std::array<torch::Tensor, 3>{n.anchors, n.neighbours.slice(1, 0, k - 1), n.neighbours.slice(1, 1, k)};  // [A, k-1, d]
  };
  const auto p = corners(truth.points), q = corners(out.uv), m = corners(masks.detach());
  const torch::Tensor normal = truth.normals.slice(0, 0, a).unsqueeze(1);
  const torch::Tensor area3 = (torch::cross(p[1] - p[0], p[2] - p[0], 2) * normal).sum(2);                   // [A, k-1]
  const torch::Tensor e1 = q[1] - q[0], e2 = q[2] - q[0];
  const torch::Tensor area2 = e1.select(2, 0) * e2.select(2, 1) - e1.select(2, 1) * e2.select(2, 0);        // [A, k-1]
  const torch::Tensor valid = batch.neighbour_valid.slice(1, 0, k - 1) * batch.neighbour_valid.slice(1, 1, k);
  const torch::Tensor weight = m[0] * m[1] * m[2] * valid.unsqueeze(2);                                       // [A, k-1, K]
  const torch::Tensor agree = (area2 * torch::sign(area3)).unsqueeze(2);                                     // > 0: same orientation
  const torch::Tensor orientation = torch::where((weight * agree).sum(torch::IntArrayRef{0, 1}) >= 0, 1.0, -1.0).detach();     // [K]
  const torch::Tensor folded = (weight * torch::relu(-orientation * agree)).sum();
  return folded / (weight * area3.abs().unsqueeze(2)).sum().clamp_min(1e-12);
}

torch::Tensor prior_loss(const AuvNetOutput& out, const BatchTargets& truth) {
  if (!truth.prior_masks.defined()) return torch::zeros({}, out.uv.options());
  const bool two_charts = out.masks.size(1) == 2;
  const torch::Tensor mask_error = two_charts ? (out.masks.select(1, 0) - truth.prior_masks.select(1, 0)).pow(2)
                                              : (out.masks - truth.prior_masks).pow(2).sum(1);
  return (mask_error + (out.uv - truth.prior_uv).pow(2).sum(1)).mean();
}

}  // namespace

torch::Tensor LossTerms::total(const LossWeights& w) const {
  return w.color * color + w.normal * normal + w.xyz * xyz + w.smooth * smooth + w.prior * prior + w.fold * fold;
}

BatchTargets BatchTargets::gather(const TrainingShape& shape, const Batch& batch) {
  auto at = [&](const torch::Tensor& t) { return t.defined() ? t.index_select(0, batch.indices) : t; };
  return {at(shape.points), at(shape.normals), at(shape.colors), at(shape.prior_masks), at(shape.prior_uv)};
}

LossTerms compute_losses(const AuvNetOutput& out, const BatchTargets& truth, const Batch& batch, bool prior_active) {
  const torch::Tensor masks = prior_active && truth.prior_masks.defined() ? truth.prior_masks : out.masks;
  LossTerms terms;
  terms.color = masked_mse(out, masks, 0, truth.colors);
  terms.normal = masked_mse(out, masks, 3, (truth.normals + 1) / 2);
  terms.xyz = masked_mse(out, masks, 6, truth.points + 0.5);
  terms.smooth = smoothness(out, truth, batch);
  terms.prior = prior_loss(out, truth);
  terms.fold = fold_penalty(out, truth, batch, masks);
  return terms;
}

}  // namespace auvnet::learn
