#pragma once
// What the model files of both kinds share: a LibTorch archive with a "kind" entry, written
// atomically.
#include <filesystem>
#include <string>

#include <torch/torch.h>

namespace auvnet::synth {

// Writes `archive` to `file` atomically (temporary name, then rename). Throws SynthError naming
// the file and `what` it holds.
void write_model_archive(torch::serialize::OutputArchive& archive, const std::filesystem::path& file,
                         const std::string& what);

// The "kind" entry of a model file. Throws SynthError naming the file when it is missing or is
// not a model file.
std::string model_kind(const std::filesystem::path& file);

}  // namespace auvnet::synth
