#pragma once
// The linear morphable model of aligned textures (the paper's Sec. 4.3 baseline): the training
// set's mean texture plus its principal components, found by a thin SVD of the centred N x D data
// matrix (D = 3 H W, N tens to hundreds of textures, so never a D x D covariance). A texture is
// mean + c^T components; new ones draw each coefficient c_k from a Gaussian of the training set's
// variance along component k, s_k^2 / (N - 1) for singular value s_k.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <torch/torch.h>

#include "auvnet/synth/texture_model.h"
#include "auvnet/synth/texture_set.h"

namespace auvnet::synth {

class MorphableModel : public TextureModel {
 public:
  // The model of `set` (N >= 2 textures) with its `components` leading components, 0 for all
  // N - 1 (the rank of the centred data: the training textures are then reproduced exactly).
  // Throws SynthError when there are fewer than 2 textures or more components than N - 1.
  static MorphableModel fit(const TextureSet& set, int components);

  // Reads a model written by save(). Throws SynthError naming the file when it is missing,
  // damaged or not a linear model.
  static std::unique_ptr<MorphableModel> load(const std::filesystem::path& file);

  std::string kind() const override { return "linear"; }
  int charts() const override { return charts_; }
  int chart_size() const override { return chart_size_; }
  torch::Tensor sample(int count, std::uint64_t seed) const override;
  torch::Tensor interpolate(const torch::Tensor& from, const torch::Tensor& to, int steps) const override;
  void save(const std::filesystem::path& file) const override;

  // Coefficients [B, K] of textures [B, 3, H, W] (their projection onto the components).
  torch::Tensor encode(const torch::Tensor& images) const;
  // Textures [B, 3, H, W] in [0, 1] of coefficients [B, K].
  torch::Tensor decode(const torch::Tensor& coefficients) const;
  // `count` coefficient vectors [count, K] drawn from the model's Gaussian: what sample() decodes.
  torch::Tensor sample_coefficients(int count, std::uint64_t seed) const;

  int components() const { return static_cast<int>(stddevs_.size(0)); }
  // Standard deviation of the training set along each component [K], largest first.
  const torch::Tensor& stddevs() const { return stddevs_; }
  // Each component's share of the training set's total variance [K] (all N - 1 of them sum to 1).
  torch::Tensor explained_variance() const;
  const torch::Tensor& mean() const { return mean_; }  // [3, H, W]

 private:
  MorphableModel() = default;
  void check_images(const torch::Tensor& images, const char* what) const;

  torch::Tensor mean_;        // [3, H, W] float32
  torch::Tensor components_;  // [K, 3 H W] float32, orthonormal rows
  torch::Tensor stddevs_;     // [K] float32
  double total_variance_ = 0;  // the training set's, over all N - 1 components
  int charts_ = 1, chart_size_ = 0;
};

}  // namespace auvnet::synth
