#include "auvnet/synth/texture_model.h"

#include "auvnet/learn/archive_file.h"
#include "auvnet/learn/error.h"
#include "auvnet/synth/error.h"
#include "auvnet/synth/generator_model.h"
#include "auvnet/synth/morphable_model.h"
#include "model_file.h"

namespace fs = std::filesystem;

namespace auvnet::synth {

void write_model_archive(torch::serialize::OutputArchive& archive, const fs::path& file, const std::string& what) {
  try {
    learn::write_archive(archive, file, what);
  } catch (const learn::LearnError& e) {
    throw SynthError(e.what());
  }
}

std::string model_kind(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw SynthError(file.string() + ": no such model file");
  c10::IValue kind;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(file.string(), torch::kCPU);
    archive.read("kind", kind);
  } catch (const c10::Error& e) {
    throw SynthError(file.string() + ": not a readable model file (" + e.what_without_backtrace() + ")");
  }
  if (!kind.isString()) throw SynthError(file.string() + ": not a model file of auv-synth (no kind)");
  return kind.toStringRef();
}

std::unique_ptr<TextureModel> load_texture_model(const fs::path& file, torch::Device device) {
  const std::string kind = model_kind(file);
  if (kind == "linear") return MorphableModel::load(file);
  if (kind == "generator") return GeneratorModel::load(file, device);
  throw SynthError(file.string() + ": a model of unknown kind '" + kind + "' (auv-synth knows linear and generator)");
}

}  // namespace auvnet::synth
