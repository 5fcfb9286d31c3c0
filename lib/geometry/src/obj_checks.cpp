#include "obj_checks.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "auvnet/geometry/error.h"

namespace fs = std::filesystem;

namespace auvnet::geometry {

namespace {

std::string trimmed(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t\r") + 1 - begin);
}

bool starts_with_keyword(const std::string& line, const char* keyword) {
  const size_t n = std::char_traits<char>::length(keyword);
  return line.compare(0, n, keyword) == 0 && line.size() > n && (line[n] == ' ' || line[n] == '\t');
}

// The corners of a face line ("f 1/2/3 4/5/6 ..."), each as its slash pattern: "n/n/n", "n//n" ...
// An empty index ("3/" where the others say "3/7") shows as a pattern of its own.
std::vector<std::string> corner_patterns(const std::string& face) {
  if (face.size() < 2) return {};  // no face before a file's only face (fuzz/regressions/obj)
  std::istringstream words(face.substr(2));
  std::vector<std::string> patterns;
  for (std::string corner; words >> corner;) {
    std::string pattern;
    bool in_number = false;
    for (char c : corner) {
      if (c == '/') pattern += '/', in_number = false;
      else if (!in_number) pattern += 'n', in_number = true;
    }
    patterns.push_back(pattern);
  }
  return patterns;
}

// A file cut while its last face was written: fewer than three corners, or corners that do not
// follow the pattern of the face before it (a "1/1/1 2/2/2 3/" tail).
bool cut_short(const std::string& last_face, const std::string& previous_face) {
  const std::vector<std::string> last = corner_patterns(last_face);
  if (last.size() < 3) return true;
  const std::vector<std::string> before = corner_patterns(previous_face);
  const std::string expected = before.empty() ? last.front() : before.front();
  return std::any_of(last.begin(), last.end(), [&](const std::string& p) { return p != expected; });
}

// Assimp takes the rest of the line as one file name; exporters also write several, space separated.
// Returns the libraries that exist.
std::vector<fs::path> existing_libraries(const std::string& written, const fs::path& folder) {
  auto found = [&](std::string name) -> std::optional<fs::path> {
    std::replace(name.begin(), name.end(), '\\', '/');
    for (const fs::path& candidate : {folder / name, folder / fs::path(name).filename()}) {
      if (fs::is_regular_file(candidate)) return candidate;
    }
    return std::nullopt;
  };
  if (const auto whole = found(written)) return {*whole};
  std::vector<fs::path> libraries;
  std::istringstream names(written);
  for (std::string name; names >> name;) {
    if (const auto library = found(name)) libraries.push_back(*library);
  }
  return libraries;
}

// Assimp's MTL reader gives a texture statement before the first "newmtl" to a material that does
// not exist, and crashes (fuzz/known/obj/assimp-segv.obj-mtl: "map_d texture.png" on line 1).
void check_mtl_text(const fs::path& mtl) {
  std::ifstream in(mtl, std::ios::binary);
  long number = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++number;
    const std::string line = trimmed(raw);
    if (starts_with_keyword(line, "newmtl")) return;
    const bool texture = line.rfind("map_", 0) == 0 || starts_with_keyword(line, "bump") ||
                         starts_with_keyword(line, "disp") || starts_with_keyword(line, "decal") ||
                         starts_with_keyword(line, "refl") || starts_with_keyword(line, "norm");
    if (texture) {
      throw GeometryError(mtl.string() + ": line " + std::to_string(number) + ": a texture before any 'newmtl' ('" +
                          line.substr(0, 80) + "'): it belongs to no material");
    }
  }
}

}  // namespace

void check_obj_text(const fs::path& obj, const std::function<void(const std::string&)>& warn) {
  std::ifstream in(obj, std::ios::binary);
  if (!in) throw GeometryError(obj.string() + ": cannot read");
  std::string raw, last_face, previous_face;
  long number = 0;
  bool ends_with_newline = true, last_line_is_face = false;
  while (std::getline(in, raw)) {
    ++number;
    ends_with_newline = !in.eof();
    const std::string line = trimmed(raw);
    if (starts_with_keyword(line, "v") || starts_with_keyword(line, "vt") || starts_with_keyword(line, "vn")) {
      // Numbers have digits, signs, points and exponents; "nan", "inf" and "1.#IND" have letters.
      const auto letter = std::find_if(line.begin() + 2, line.end(), [](char c) {
        return std::isalpha(static_cast<unsigned char>(c)) && c != 'e' && c != 'E';
      });
      if (letter != line.end()) {
        throw GeometryError(obj.string() + ": line " + std::to_string(number) +
                            ": a coordinate that is not a finite number ('" + line.substr(0, 80) + "')");
      }
    } else if (starts_with_keyword(line, "f")) {
      previous_face = std::move(last_face);
      last_face = line;
    } else if (starts_with_keyword(line, "mtllib")) {
      const std::string written = trimmed(line.substr(6));
      const std::vector<fs::path> libraries = existing_libraries(written, obj.parent_path());
      if (libraries.empty() && warn) {
        warn(obj.string() + ": material library '" + written + "' not found; the mesh keeps default materials");
      }
      for (const fs::path& library : libraries) check_mtl_text(library);
    }
    if (!line.empty()) last_line_is_face = starts_with_keyword(line, "f");
  }
  // Only the very last line can be cut; a complete file may still lack its final newline.
  if (!ends_with_newline && last_line_is_face && cut_short(last_face, previous_face)) {
    throw GeometryError(obj.string() + ": line " + std::to_string(number) +
                        ": the file ends inside a face (cut short?): '" + last_face.substr(0, 80) + "'");
  }
}

}  // namespace auvnet::geometry
