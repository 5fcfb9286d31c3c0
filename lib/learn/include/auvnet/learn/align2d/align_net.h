#pragma once
// The 2D texture alignment module of the paper's Sec. 3.1 (Fig. 3): a 2D CNN encoder (image ->
// basis coefficients + shape code), a UV mapper (canvas point + code -> uv) and one basis
// generator (uv -> N gray basis values). A pixel's gray value is its basis row times the image's
// coefficients, so every image must be a combination of the same N basis images seen through its
// own UV map: the PCA-like bottleneck that forces the maps to align the images.
// Coordinates: canvas points and uv are in [-1, 1]^2, x to the right, y down (image rows).
#include <torch/torch.h>

#include "auvnet/learn/align2d/image_encoder.h"
#include "auvnet/learn/basis_generator.h"
#include "auvnet/learn/mlp.h"

namespace auvnet::learn::align2d {

struct AlignNetOptions {
  EncoderOptions encoder;
  int uv_mapper_width = 128;
  int uv_mapper_layers = 3;  // hidden layers
  GeneratorOptions generator{128, 128};  // width G, N bases (the paper's N = 128)
  int octaves = 0;  // frequency bands of uv given to the generator (0: uv alone, as the paper)

  // Throws LearnError when sizes do not fit together.
  void validate() const;
};

struct AlignOutput {
  torch::Tensor uv;    // [B, P, 2]
  torch::Tensor gray;  // [B, P]
};

struct AlignNetImpl : torch::nn::Module {
  explicit AlignNetImpl(const AlignNetOptions& options);

  // images [B, 1, S, S] -> {z [B, shape_code], coefficients [B, bases]}
  std::pair<torch::Tensor, torch::Tensor> encode(const torch::Tensor& images);

  // points [P, 2] of the image coded by z [shape_code] -> uv [P, 2]
  torch::Tensor map(const torch::Tensor& points, const torch::Tensor& z);

  // uv [P, 2] -> the basis values there [P, N], through the frequency bands opened so far.
  torch::Tensor basis(const torch::Tensor& uv);

  // images [B, 1, S, S], points [B, P, 2] on their canvases -> uv and the reconstructed gray values.
  AlignOutput forward(const torch::Tensor& images, const torch::Tensor& points);

  // How far the frequency bands are open, in bands (frequency_encoding.h); all of them unless set.
  void set_band_progress(double progress) { band_progress_ = progress; }

  AlignNetOptions options;
  ImageEncoder encoder{nullptr};
  ConditionedMlp uv_mapper{nullptr};
  BasisGenerator generator{nullptr};

 private:
  double band_progress_;
};
TORCH_MODULE(AlignNet);

// The S x S pixel centres of the canvas in [-1, 1]^2, row by row: [S * S, 2] (x, y).
torch::Tensor pixel_centres(int side);

// uv of `points` [I, C, 2] of every image of `images` [I, 1, S, S], in batches without gradients:
// [I, C, 2].
torch::Tensor map_points(AlignNet& net, const torch::Tensor& images, const torch::Tensor& points, int batch = 32);

}  // namespace auvnet::learn::align2d
