#pragma once
// Writing files so that a reader never sees a half-written one: write beside the target under a
// temporary name, then rename (atomic on POSIX file systems).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace auvnet::geometry {

// Calls write(temporary) for a unique temporary path in the target's folder (created if needed),
// then renames it to `target`. `write` may make a folder there instead of a file: it then
// replaces the folder `target` whole. On any exception the temporary file (or folder) is removed
// and `target` is left as it was.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

// write_atomically for a text file. Throws GeometryError naming the file.
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

// Removes the temporary files (and folders) that write_atomically left in `folder` (not below it)
// when its process was killed: those whose writing process no longer runs on this machine. Files of live
// writers (another shard's process on the same dataset) are kept. Returns the paths removed.
std::vector<std::filesystem::path> remove_stale_temporaries(const std::filesystem::path& folder);

// True when `name` is a temporary name write_atomically makes; sets `pid` to its writer's.
bool is_temporary_name(const std::string& name, long* pid);

}  // namespace auvnet::geometry
