#pragma once
// Coarse-to-fine frequency encoding of uv for a basis generator (the 2D alignment module's, and
// the 3D model's when a preset asks for bands). A plain MLP on uv (the paper's generator) is too
// smooth at the widths that fit a CPU to draw sharp edges (a face photograph's, a car's windows),
// and blurry basis images pull the maps towards alignment only weakly. Sine and
// cosine bands of uv let the generator draw edges; opening them one by one during training (the
// window of BARF, Lin et al. 2021, which solved the same joint problem of registration and a
// neural image) keeps the early, coarse bases smooth, so that far-off maps still feel a pull.
#include <torch/torch.h>

namespace auvnet::learn {

// uv [P, 2] -> [P, 2 + 4 * octaves]: uv, then sin(2^k pi uv) and cos(2^k pi uv) for k < octaves,
// band k weighted by (1 - cos(pi * clamp(progress - k, 0, 1))) / 2. progress >= octaves: every
// band fully open; 0: uv alone counts (the bands are all zero). octaves 0: uv itself.
torch::Tensor encode_frequencies(const torch::Tensor& uv, int octaves, double progress);

inline int encoded_size(int octaves) { return 2 + 4 * octaves; }

}  // namespace auvnet::learn
