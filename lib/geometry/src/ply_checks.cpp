#include "ply_checks.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "auvnet/geometry/error.h"

namespace fs = std::filesystem;

namespace auvnet::geometry {

void check_ply_header(const fs::path& ply) {
  std::ifstream in(ply, std::ios::binary);
  if (!in) throw GeometryError(ply.string() + ": cannot read");
  auto fail = [&](const std::string& what) { throw GeometryError(ply.string() + ": " + what); };
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) fail("not a PLY file (no 'ply' line)");
  bool ascii = false;
  struct Element {
    std::string name;
    unsigned long long count = 0, properties = 0;
  };
  std::vector<Element> elements;
  // A real header is a few hundred bytes; 64 KB without end_header is no header.
  for (int lines = 0; std::getline(in, line); ++lines) {
    if (lines > 4096) fail("no end_header in its first 4096 lines");
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      std::string format;
      words >> format;
      ascii = format == "ascii";
    } else if (keyword == "element") {
      Element e;
      if (!(words >> e.name >> e.count)) fail("malformed header line '" + line.substr(0, 80) + "'");
      elements.push_back(e);
    } else if (keyword == "property" && !elements.empty()) {
      ++elements.back().properties;
    } else if (keyword == "end_header") {
      const auto body = static_cast<unsigned long long>(fs::file_size(ply) - static_cast<std::uintmax_t>(in.tellg()));
      unsigned long long needed = 0;
      for (const Element& e : elements) {
        const unsigned long long each = (e.properties == 0 ? 1 : e.properties) * (ascii ? 2 : 1);
        if (e.count > body / each || needed > body - e.count * each) {
          fail("the header declares " + std::to_string(e.count) + " " + e.name + " elements, more than its " +
               std::to_string(body) + " bytes of data can hold (a damaged or hostile header?)");
        }
        needed += e.count * each;
      }
      return;
    }
  }
  fail("no end_header: the file ends inside its header");
}

}  // namespace auvnet::geometry
