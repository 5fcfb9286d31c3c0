#pragma once
// Private to the synthesis layer: differentiable augmentation (Zhao et al. 2020, "Differentiable
// Augmentation for Data-Efficient GAN Training"). The discriminator sees every image, real or
// generated, through the same random colour shift, translation and cutout; because each of them
// is differentiable, the generator still learns through them, and the discriminator cannot
// memorise a few dozen training textures.
#include <torch/torch.h>

namespace auvnet::synth {

// images [N, 3, H, W] in [-1, 1] -> augmented [N, 3, H, W], per image: brightness +-0.5,
// saturation x[0, 2], contrast x[0.5, 1.5], translation by up to 1/8 of each side (zeros come in),
// and a zeroed rectangle of half of each side. Random draws come from `generator` (CPU, so that
// a seed gives the same augmentation on every device) and are moved to the images' device.
torch::Tensor diff_augment(const torch::Tensor& images, at::Generator& generator);

}  // namespace auvnet::synth
