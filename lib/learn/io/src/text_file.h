#pragma once
// Private to learn_io: whole files in and out, with the learner's error type. Writing goes through
// the geometry layer's temporary-and-rename, so nothing half-written is ever left behind.
#include <filesystem>
#include <string>

namespace auvnet::learn {

// The file's bytes; throws LearnError naming the file when it cannot be read.
std::string read_text(const std::filesystem::path& file);

// Replaces the file with `bytes` atomically; throws LearnError naming the file.
void write_text(const std::filesystem::path& file, const std::string& bytes);

}  // namespace auvnet::learn
