#pragma once
// AUV-Net (Fig. 4): encoder, shared UV mapper, masker and K basis generators.
#include <torch/torch.h>
#include <vector>

#include "auvnet/learn/basis_generator.h"
#include "auvnet/learn/encoder.h"
#include "auvnet/learn/masker.h"
#include "auvnet/learn/model_options.h"
#include "auvnet/learn/uv_mapper.h"

namespace auvnet::learn {

struct ShapeCode {
  torch::Tensor z;             // [shape_code]
  torch::Tensor coefficients;  // [coefficient_count]
};

struct AuvNetOutput {
  torch::Tensor uv;                     // [P, 2]
  torch::Tensor masks;                  // [P, charts]
  std::vector<torch::Tensor> channels;  // per chart [P, 9]: RGB, (normal+1)/2, xyz+0.5
};

struct AuvNetImpl : torch::nn::Module {
  explicit AuvNetImpl(const ModelOptions& options);

  // voxels [5, R, R, R] of one shape -> its code and coefficients.
  ShapeCode encode(const torch::Tensor& voxels);

  // The coefficients of generator k, [bases_k * 9].
  torch::Tensor generator_coefficients(const ShapeCode& code, int k) const;

  // points [P, 3], normals [P, 3] of the shape coded by `code` -> uv, masks, every chart's output.
  AuvNetOutput forward(const ShapeCode& code, const torch::Tensor& points, const torch::Tensor& normals);

  // Generator k's output [P, 9] at uv [P, 2] for the shape coded by `code`, through the frequency
  // bands opened so far.
  torch::Tensor render_chart(int k, const torch::Tensor& uv, const ShapeCode& code);

  // How far the generators' frequency bands are open, in bands (frequency_encoding.h): all of them
  // unless the trainer's schedule says otherwise.
  void set_band_progress(double progress) { band_progress_ = progress; }
  double band_progress() const { return band_progress_; }

  ModelOptions options;
  Encoder encoder{nullptr};
  UvMapper uv_mapper{nullptr};
  Masker masker{nullptr};
  std::vector<BasisGenerator> generators;

 private:
  double band_progress_;
};
TORCH_MODULE(AuvNet);

}  // namespace auvnet::learn
