#include "ply_checks.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "auvnet/geometry/error.h"

namespace fs = std::filesystem;

namespace auvnet::geometry {

namespace {

bool is_ply_type(const std::string& type) {
  static const char* const kTypes[] = {"char",  "uchar", "short", "ushort", "int",    "uint",   "float",   "double",
                                       "int8",  "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  for (const char* known : kTypes) {
    if (type == known) return true;
  }
  return false;
}

// "property TYPE NAME" or "property list COUNT_TYPE ITEM_TYPE NAME", nothing after.
bool is_property_line(std::istringstream& words) {
  std::string type, name, rest;
  if (!(words >> type)) return false;
  if (type == "list") {
    std::string count_type, item_type;
    if (!(words >> count_type >> item_type) || !is_ply_type(count_type) || !is_ply_type(item_type)) return false;
  } else if (!is_ply_type(type)) {
    return false;
  }
  return static_cast<bool>(words >> name) && !(words >> rest);
}

}  // namespace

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
  // Every header line is checked against PLY's small grammar: Debian's Assimp reads past a damaged
  // one into a bad free or a bus error (fuzz/regressions/ply).
  for (int lines = 0; std::getline(in, line); ++lines) {
    if (lines > 4096) fail("no end_header in its first 4096 lines");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto malformed = [&] { fail("line " + std::to_string(lines + 2) + ": malformed header line '" + line.substr(0, 80) + "'"); };
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword)) continue;  // a blank line
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      std::string format, version, rest;
      if (!(words >> format >> version) || (words >> rest) ||
          (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")) {
        malformed();
      }
      ascii = format == "ascii";
    } else if (keyword == "element") {
      Element e;
      std::string rest;
      if (!(words >> e.name >> e.count) || (words >> rest)) malformed();
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty() || !is_property_line(words)) malformed();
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
    } else {
      malformed();
    }
  }
  fail("no end_header: the file ends inside its header");
}

}  // namespace auvnet::geometry
