#include "ply_checks.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "auvnet/geometry/error.h"

namespace fs = std::filesystem;

namespace auvnet::geometry {

namespace {

// PLY's scalar types, each under both of its names.
enum class Scalar { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

std::optional<Scalar> scalar_named(const std::string& type) {
  static const std::pair<const char*, Scalar> kNames[] = {
      {"char", Scalar::kInt8},     {"int8", Scalar::kInt8},       {"uchar", Scalar::kUint8},
      {"uint8", Scalar::kUint8},   {"short", Scalar::kInt16},     {"int16", Scalar::kInt16},
      {"ushort", Scalar::kUint16}, {"uint16", Scalar::kUint16},   {"int", Scalar::kInt32},
      {"int32", Scalar::kInt32},   {"uint", Scalar::kUint32},     {"uint32", Scalar::kUint32},
      {"float", Scalar::kFloat32}, {"float32", Scalar::kFloat32}, {"double", Scalar::kFloat64},
      {"float64", Scalar::kFloat64}};
  for (const auto& [name, scalar] : kNames) {
    if (type == name) return scalar;
  }
  return std::nullopt;
}

struct Property {
  bool list = false;
  Scalar count_type = Scalar::kUint8;  // of a list's length
  Scalar type = Scalar::kFloat32;      // of the value, or of each of a list's items
  std::string name;
};

struct Element {
  std::string name;
  unsigned long long count = 0;
  std::vector<Property> properties;
};

// "property TYPE NAME" or "property list COUNT_TYPE ITEM_TYPE NAME", nothing after.
bool read_property_line(std::istringstream& words, Property* property) {
  std::string type, count_type, rest;
  if (!(words >> type)) return false;
  property->list = type == "list";
  if (property->list) {
    if (!(words >> count_type >> type) || !scalar_named(count_type)) return false;
    property->count_type = *scalar_named(count_type);
  }
  if (!scalar_named(type)) return false;
  property->type = *scalar_named(type);
  return static_cast<bool>(words >> property->name) && !(words >> rest);
}

// The values of a PLY body one at a time, in ASCII or binary (either byte order). An ASCII body
// holds one element per line, as Assimp reads it: a line with fewer values than its element has
// properties sent Assimp's reader into the following lines and past 2 GB (fuzz/regressions/ply).
class BodyValues {
 public:
  BodyValues(std::string bytes, bool ascii, bool big_endian)
      : bytes_(std::move(bytes)), ascii_(ascii), big_endian_(big_endian) {}

  // Starts the next element: in ASCII, its line (blank lines are skipped). False where the file ends.
  bool start_element() {
    if (!ascii_) return true;
    words_.clear();
    while (words_.empty() && at_ < bytes_.size()) {
      const size_t end = std::min(bytes_.find('\n', at_), bytes_.size());
      std::istringstream line(bytes_.substr(at_, end - at_));
      for (std::string word; line >> word;) words_.push_back(word);
      at_ = end + 1;
    }
    next_word_ = 0;
    return !words_.empty();
  }

  // The number of the element's line's values that were not read (ASCII; 0 in binary).
  size_t unread() const { return ascii_ ? words_.size() - next_word_ : 0; }

  // The element's next value, read as `type`; false where it is cut off or (ASCII) no number.
  bool next(Scalar type, double* value) {
    return ascii_ ? next_word(value) : next_binary(type, value);
  }

 private:
  bool next_word(double* value) {
    if (next_word_ == words_.size()) return false;
    const std::string& word = words_[next_word_++];
    char* end = nullptr;
    *value = std::strtod(word.c_str(), &end);
    return end == word.c_str() + word.size();
  }

  bool next_binary(Scalar type, double* value) {
    static constexpr size_t kSizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
    const size_t size = kSizes[static_cast<int>(type)];
    if (bytes_.size() - at_ < size) return false;
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + at_, size);
    at_ += size;
    if (big_endian_) std::reverse(raw, raw + size);  // the machines this runs on are little-endian
    auto as = [&](auto zero) {
      std::memcpy(&zero, raw, sizeof zero);
      return static_cast<double>(zero);
    };
    switch (type) {
      case Scalar::kInt8: *value = as(std::int8_t{}); break;
      case Scalar::kUint8: *value = as(std::uint8_t{}); break;
      case Scalar::kInt16: *value = as(std::int16_t{}); break;
      case Scalar::kUint16: *value = as(std::uint16_t{}); break;
      case Scalar::kInt32: *value = as(std::int32_t{}); break;
      case Scalar::kUint32: *value = as(std::uint32_t{}); break;
      case Scalar::kFloat32: *value = as(float{}); break;
      case Scalar::kFloat64: *value = as(double{}); break;
    }
    return true;
  }

  std::string bytes_;
  size_t at_ = 0;
  bool ascii_, big_endian_;
  std::vector<std::string> words_;  // the ASCII element's values
  size_t next_word_ = 0;
};

std::string number(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

// Every element of the body read as the header declares it. Assimp's reader indexes the vertices
// with whatever a face list says and reserves whatever a list count says: a damaged ASCII body
// ran it into a bus error and past 2 GB (fuzz/regressions/ply).
void check_ply_body(const fs::path& ply, std::string bytes, bool ascii, bool big_endian,
                    const std::vector<Element>& elements) {
  unsigned long long vertices = 0;
  for (const Element& e : elements) {
    if (e.name == "vertex") vertices = e.count;
  }
  BodyValues values(std::move(bytes), ascii, big_endian);
  for (const Element& e : elements) {
    for (unsigned long long i = 0; i < e.count; ++i) {
      const auto fail = [&](const std::string& what) {
        throw GeometryError(ply.string() + ": " + e.name + " " + std::to_string(i) + " of " +
                            std::to_string(e.count) + ": " + what);
      };
      if (!values.start_element()) fail("the file ends before it");
      for (const Property& p : e.properties) {
        double value = 0;
        const auto read = [&](Scalar type) {
          if (!values.next(type, &value)) fail("'" + p.name + "' is cut off or not a number");
        };
        if (!p.list) {
          read(p.type);
          continue;
        }
        read(p.count_type);
        if (!(value >= 0 && value <= 1e6 && value == std::floor(value))) {
          fail("a list of " + number(value) + " '" + p.name + "' items");
        }
        const bool indices = e.name == "face" && (p.name == "vertex_index" || p.name == "vertex_indices");
        // Assimp's post-processing runs into a bus error on a face of no corners (fuzz/regressions/ply).
        if (indices && value < 3) fail("a face of " + number(value) + " corners");
        for (long k = 0, n = static_cast<long>(value); k < n; ++k) {
          read(p.type);
          if (indices && !(value >= 0 && value < static_cast<double>(vertices) && value == std::floor(value))) {
            fail("vertex index " + number(value) + " outside the " + std::to_string(vertices) + " vertices");
          }
        }
      }
      if (values.unread() > 0) fail("its line holds " + std::to_string(values.unread()) + " values more than its properties");
    }
  }
}

}  // namespace

void check_ply(const fs::path& ply) {
  std::ifstream in(ply, std::ios::binary);
  if (!in) throw GeometryError(ply.string() + ": cannot read");
  auto fail = [&](const std::string& what) { throw GeometryError(ply.string() + ": " + what); };
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) fail("not a PLY file (no 'ply' line)");
  bool ascii = false, big_endian = false;
  std::vector<Element> elements;
  // A real header is a few hundred bytes; 64 KB without end_header is no header.
  // Every header line is checked against PLY's small grammar: Debian's Assimp reads past a damaged
  // one into a bad free or a bus error (fuzz/regressions/ply).
  for (int lines = 0; std::getline(in, line); ++lines) {
    if (lines > 4096) fail("no end_header in its first 4096 lines");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto malformed = [&] { fail("line " + std::to_string(lines + 2) + ": malformed header line '" + line.substr(0, 80) + "'"); };
    // Words are split at spaces and tabs only, as Assimp splits them: a header line with any other
    // control character is read differently by the two (an "end_header\v" Assimp read past).
    const bool control = std::any_of(line.begin(), line.end(), [](char c) {
      return std::iscntrl(static_cast<unsigned char>(c)) && c != '\t';
    });
    if (control) malformed();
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
      big_endian = format == "binary_big_endian";
    } else if (keyword == "element") {
      Element e;
      std::string rest;
      if (!(words >> e.name >> e.count) || (words >> rest)) malformed();
      elements.push_back(e);
    } else if (keyword == "property") {
      Property property;
      if (elements.empty() || !read_property_line(words, &property)) malformed();
      elements.back().properties.push_back(property);
    } else if (keyword == "end_header") {
      if (!(words >> keyword).fail()) malformed();  // Assimp reads no end_header with more after it
      // Assimp's reader needs a vertex's x, y and z, and without z built faces on vertices it did
      // not make (bus errors in its post-processing; fuzz/regressions/ply).
      for (const Element& e : elements) {
        if (e.name != "vertex") continue;
        for (const char* axis : {"x", "y", "z"}) {
          const bool given = std::any_of(e.properties.begin(), e.properties.end(),
                                         [&](const Property& p) { return p.name == axis && !p.list; });
          if (!given) fail("the vertex element has no property '" + std::string(axis) + "'");
        }
      }
      const auto body = static_cast<unsigned long long>(fs::file_size(ply) - static_cast<std::uintmax_t>(in.tellg()));
      unsigned long long needed = 0;
      for (const Element& e : elements) {
        const unsigned long long each = (e.properties.empty() ? 1 : e.properties.size()) * (ascii ? 2 : 1);
        if (e.count > body / each || needed > body - e.count * each) {
          fail("the header declares " + std::to_string(e.count) + " " + e.name + " elements, more than its " +
               std::to_string(body) + " bytes of data can hold (a damaged or hostile header?)");
        }
        needed += e.count * each;
      }
      std::string rest(body, '\0');
      in.read(rest.data(), static_cast<std::streamsize>(body));
      rest.resize(static_cast<size_t>(in.gcount()));
      check_ply_body(ply, std::move(rest), ascii, big_endian, elements);
      return;
    } else {
      malformed();
    }
  }
  fail("no end_header: the file ends inside its header");
}

}  // namespace auvnet::geometry
