#pragma once
// LibTorch archives (checkpoints, auv-synth's and auv-svr's model files) written so that no
// broken or half-written file is ever left under the final name; zip_checksums.h checks them on
// the way back in.
#include <filesystem>
#include <string>

#include <torch/serialize/archive.h>

namespace auvnet::learn {

// Writes `archive` to `file` (its folder made if needed) through memory (LibTorch's own file
// writer reports a full disk from its destructor, which ends the process) and a temporary name
// beside it, renamed into place: a crash or a full disk never leaves a broken or temporary file
// behind. Throws LearnError "FILE: cannot write the WHAT (why)".
void write_archive(torch::serialize::OutputArchive& archive, const std::filesystem::path& file, const std::string& what);

}  // namespace auvnet::learn
