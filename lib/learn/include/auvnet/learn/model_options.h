#pragma once
// Sizes of every box of the paper's Fig. 4, as a preset gives them (data/configs/*.toml, [model]).
// The defaults are the reference implementation's sizes for cars.
#include <string>
#include <vector>

namespace auvnet::learn {

struct GeneratorOptions {
  int width = 1024;  // hidden width G
  int bases = 64;    // basis images
};

enum class MaskerKind {
  two_charts,  // [xyz, normal, z] -> one sigmoid: chart 0 where it is 1, chart 1 where it is 0
  chair,       // supplementary Sec. 2.6: predicted normal gated by the true one, times a mask
  softmax,     // [xyz, normal, z] -> one logit per chart, softmax: any number of charts >= 2
};

// The preset's name of a masker kind ("two-charts", "chair", "softmax"), and back (false: unknown).
const char* masker_name(MaskerKind kind);
bool masker_from_name(const std::string& name, MaskerKind* kind);

struct ModelOptions {
  int voxel_resolution = 64;
  std::vector<int> encoder_channels = {32, 64, 128, 256};  // the stride-2 convolutions
  int encoder_features = 512;                              // the last convolution, to 1^3
  int shape_code = 256;                                    // z
  int uv_mapper_width = 1024;
  int uv_mapper_layers = 3;  // hidden layers
  int masker_width = 512;
  int masker_layers = 3;
  MaskerKind masker = MaskerKind::two_charts;
  std::vector<GeneratorOptions> generators = {{1024, 64}, {128, 16}};
  // Sine and cosine bands of uv the basis generators read beside uv (frequency_encoding.h), opened
  // by the schedule's `bands`; 0: uv alone, as the paper.
  int generator_octaves = 0;

  int charts() const { return static_cast<int>(generators.size()); }
  // Coefficients the encoder predicts: basis count x 9 channels, summed over the generators.
  int coefficient_count() const;
  // Throws LearnError when sizes do not fit together (e.g. 4 generators with a two-chart masker).
  void validate() const;
};

}  // namespace auvnet::learn
