#include "auvnet/geometry/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <fstream>

#include "auvnet/geometry/error.h"

namespace fs = std::filesystem;

namespace auvnet::geometry {

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  static std::atomic<unsigned> counter{0};
  std::error_code error;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), error);
  if (error) {
    throw GeometryError(target.string() + ": cannot create its folder " + target.parent_path().string() + " (" +
                        error.message() + ")");
  }
  // Hidden, and unique per process and call, so parallel writers never share a temporary file.
  const fs::path temporary = target.parent_path() / ("." + target.filename().string() + ".tmp" +
                                                     std::to_string(::getpid()) + "-" +
                                                     std::to_string(counter++));
  try {
    write(temporary);
    fs::rename(temporary, target);
  } catch (const fs::filesystem_error& e) {
    fs::remove(temporary, error);
    throw GeometryError(target.string() + ": cannot move the finished file into place (" + e.code().message() + ")");
  } catch (...) {
    fs::remove(temporary, error);
    throw;
  }
}

void write_text_atomically(const fs::path& target, const std::string& text) {
  write_atomically(target, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw GeometryError(target.string() + ": cannot write (disk full or no permission?)");
  });
}

}  // namespace auvnet::geometry
