#pragma once
// Writing files so that a reader never sees a half-written one: write beside the target under a
// temporary name, then rename (atomic on POSIX file systems).
#include <filesystem>
#include <functional>
#include <string>

namespace auvnet::geometry {

// Calls write(temporary) for a unique temporary path in the target's folder (created if needed),
// then renames it to `target`. On any exception the temporary file is removed and `target` is
// left as it was.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

// write_atomically for a text file. Throws GeometryError naming the file.
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

}  // namespace auvnet::geometry
