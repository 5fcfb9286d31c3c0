#pragma once
// The five loss terms of the paper (Sec. 3.2, supplementary Sec. 2) for one step, and a fold
// penalty beyond it.
#include <torch/torch.h>

#include "auvnet/learn/auv_net.h"
#include "auvnet/learn/batch.h"

namespace auvnet::learn {

// {w_c, w_n, w_x, w_s, w_p, w_f}
struct LossWeights {
  double color = 1, normal = 1, xyz = 1, smooth = 1, prior = 0, fold = 0;
};

struct LossTerms {
  torch::Tensor color, normal, xyz, smooth, prior, fold;  // scalars
  torch::Tensor total(const LossWeights& w) const;
};

// The step's ground truth, gathered at the batch's indices.
struct BatchTargets {
  torch::Tensor points, normals, colors;  // [N, 3]
  torch::Tensor prior_masks, prior_uv;    // [N, charts], [N, 2]; undefined without a prior
  static BatchTargets gather(const TrainingShape& shape, const Batch& batch);
};

// - colour, normal, xyz: mean over points of sum_k m_k * mean_channels (chart k's output - truth)^2,
//   so each generator answers for the points of its own chart; m is the predicted mask, or the
//   prior's target mask while the prior is active (as the reference does);
// - smooth: the reference's (1 / MN) sum_i sum_j |D(p_i, p_j) - D(q_i, q_j)| T(p_i, p_j), estimated
//   from the stored neighbours: (1 / M) sum_i (count_i / P) mean_j |...|, the same value in
//   expectation without the M x N matrix;
// - prior: mean over points of the mask error plus |uv - uv target|^2; two charts use the one
//   sigmoid's error (m - n)^2 as in the paper, four charts the sum over the four masks.
//   Zero when the shape has no prior targets.
// - fold (beyond the paper): the share of UV area that is folded over. Each anchor and two of its
//   neighbours make a small surface triangle; its UV triangle's signed area is compared with the
//   3D triangle's signed area about the anchor's normal. Within each chart (weighted by the three
//   points' masks, without gradient) the orientation most of the chart's area has is the right
//   one, and the term is the UV area of the triangles with the other, over the charts' 3D area:
//   0 for a map that keeps every chart's orientation, up to about 1 for one that flips it all.
LossTerms compute_losses(const AuvNetOutput& out, const BatchTargets& truth, const Batch& batch, bool prior_active);

}  // namespace auvnet::learn
