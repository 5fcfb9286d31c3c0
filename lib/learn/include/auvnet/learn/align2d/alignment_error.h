#pragma once
// The alignment error of the 2D experiment, exact because the warps of the images are known.
// For canonical points c (a grid over the face on the unwarped canvas) and image i with warp H_i,
// the learned map sends H_i(c) to uv_i(c); perfect alignment gives the same uv_i(c) for every i.
#include <torch/torch.h>

namespace auvnet::learn::align2d {

// uv [I, C, 2]: uv_i(c) for I >= 2 images and C >= 2 canonical points.
// E = mean over c of sqrt(mean over i of |uv_i(c) - m(c)|^2), m(c) the mean over i, divided by
// sqrt(mean over c of |m(c) - mean m|^2), the spread of the means, so that shrinking the whole UV
// space does not lower E. E = 0 for perfect alignment; uv = H_i(c) (no map at all) gives the
// baseline E_0. Throws LearnError for a bad shape or means that do not spread at all.
double alignment_error(const torch::Tensor& uv);

}  // namespace auvnet::learn::align2d
