#include "text_file.h"

#include <fstream>
#include <sstream>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/error.h"
#include "auvnet/learn/error.h"

namespace auvnet::learn {

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LearnError(file.string() + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const std::filesystem::path& file, const std::string& bytes) {
  try {
    geometry::write_text_atomically(file, bytes);
  } catch (const geometry::GeometryError& e) {
    throw LearnError(e.what());
  }
}

}  // namespace auvnet::learn
