#include "auvnet/learn/archive_file.h"

#include <fstream>
#include <sstream>

#include "auvnet/learn/error.h"

namespace fs = std::filesystem;

namespace auvnet::learn {

void write_archive(torch::serialize::OutputArchive& archive, const fs::path& file, const std::string& what) {
  std::ostringstream bytes;
  archive.save_to(bytes);
  const std::string contents = bytes.str();
  const fs::path temporary = file.parent_path() / ("." + file.filename().string() + ".tmp");
  std::error_code ignored;
  try {
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) throw std::runtime_error("disk full or no permission?");
    fs::rename(temporary, file);
  } catch (const std::exception& e) {
    fs::remove(temporary, ignored);
    throw LearnError(file.string() + ": cannot write the " + what + " (" + e.what() + ")");
  }
}

}  // namespace auvnet::learn
