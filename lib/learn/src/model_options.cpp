#include "auvnet/learn/model_options.h"

#include <string>

#include "auvnet/learn/error.h"

namespace auvnet::learn {

const char* masker_name(MaskerKind kind) {
  switch (kind) {
    case MaskerKind::two_charts: return "two-charts";
    case MaskerKind::chair: return "chair";
    case MaskerKind::softmax: return "softmax";
  }
  return "?";
}

bool masker_from_name(const std::string& name, MaskerKind* kind) {
  for (MaskerKind k : {MaskerKind::two_charts, MaskerKind::chair, MaskerKind::softmax}) {
    if (name == masker_name(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

int ModelOptions::coefficient_count() const {
  int count = 0;
  for (const GeneratorOptions& g : generators) count += g.bases * 9;
  return count;
}

void ModelOptions::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw LearnError("model: " + what);
  };
  require(!encoder_channels.empty(), "encoder_channels must not be empty");
  for (int c : encoder_channels) require(c > 0, "encoder_channels must be positive");
  const int reduced = voxel_resolution >> encoder_channels.size();
  require(voxel_resolution > 0 && reduced >= 1 && (reduced << encoder_channels.size()) == voxel_resolution,
          "voxel_resolution " + std::to_string(voxel_resolution) + " must be a multiple of 2^" +
              std::to_string(encoder_channels.size()) + " (one halving per encoder channel entry)");
  require(encoder_features > 0 && shape_code > 0, "encoder_features and shape_code must be positive");
  require(uv_mapper_width > 0 && uv_mapper_layers > 0, "the UV mapper needs a positive width and layer count");
  require(masker_width > 0 && masker_layers > 0, "the masker needs a positive width and layer count");
  for (const GeneratorOptions& g : generators) require(g.width > 0 && g.bases > 0, "generator width and bases must be positive");
  require(generator_octaves >= 0 && generator_octaves <= 16, "generator_octaves must be 0 to 16");
  if (masker == MaskerKind::two_charts) require(generators.size() == 2, "a two-chart masker needs exactly 2 generators");
  if (masker == MaskerKind::chair) require(generators.size() == 4, "the chair masker needs exactly 4 generators");
  if (masker == MaskerKind::softmax) require(generators.size() >= 2, "a softmax masker needs at least 2 generators");
}

}  // namespace auvnet::learn
