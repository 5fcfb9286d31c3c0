#include "obj_checks.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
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
      // A name the system refuses (a component over 255 bytes) is a missing file, as to Assimp
      // (fuzz/regressions/obj), not an exception.
      std::error_code refused;
      if (fs::is_regular_file(candidate, refused)) return candidate;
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

// A text file's lines as Assimp's OBJ and MTL readers split them: at '\n', '\r', '\f' and NUL
// (its IsLineEnd), so that a statement after a lone '\r' or a stray NUL is a line to these checks
// as it is to Assimp (fuzz/regressions/obj: "y\0mtllib x"). Empty lines are left out; each line
// keeps the number of the '\n'-separated line it is on, for messages.
struct TextLines {
  std::vector<std::pair<long, std::string>> lines;  // (line number, trimmed text)
  bool ends_with_line_end = true;                   // false: the last line was cut off, or unterminated
};

TextLines assimp_lines(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw GeometryError(file.string() + ": cannot read");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TextLines result;
  long number = 1;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t end = std::min(text.find_first_of(std::string("\n\r\f\0", 4), begin), text.size());
    std::string line = trimmed(text.substr(begin, end - begin));
    if (!line.empty()) result.lines.emplace_back(number, std::move(line));
    if (end == text.size()) {
      result.ends_with_line_end = end == begin;
      break;
    }
    if (text[end] == '\n') ++number;
    begin = end + 1;
  }
  return result;
}

// Assimp's MTL reader gives a texture statement before the first "newmtl" to a material that does
// not exist, and crashes (fuzz/regressions/obj/mtl-texture-before-newmtl: "map_d texture.png" on
// line 1). Assimp 5.2.5 tells statements apart by their first letters: every line starting with
// 'm', 'b' or 'r', "disp", "no" or "No" goes to its texture reader, whose keywords match as
// prefixes ("bumpy" is "bump"; fuzz/regressions/obj/mtl-bump-prefix-before-newmtl), and one
// starting with 'a' is read as the material's anisotropy without looking for the material
// (mtl-a-line-before-newmtl). Before any material such a line means nothing: all are refused.
void check_mtl_text(const fs::path& mtl) {
  for (const auto& [number, line] : assimp_lines(mtl).lines) {
    if (starts_with_keyword(line, "newmtl")) return;
    const bool unchecked = line[0] == 'm' || line[0] == 'b' || line[0] == 'r' || line[0] == 'a' ||
                           line.rfind("disp", 0) == 0 || line.rfind("no", 0) == 0 || line.rfind("No", 0) == 0;
    if (unchecked) {
      throw GeometryError(mtl.string() + ": line " + std::to_string(number) +
                          ": a material statement before any 'newmtl' ('" + line.substr(0, 80) +
                          "'): it belongs to no material");
    }
  }
}

// The material libraries Assimp reads for an "mtllib" statement. Where none of the named files
// exists, Assimp opens the OBJ's own path with "mtl" for its last three letters instead (model.obj:
// model.mtl); the warning says which.
std::vector<fs::path> libraries_read(const std::string& written, const fs::path& obj,
                                     const std::function<void(const std::string&)>& warn) {
  std::vector<fs::path> libraries = existing_libraries(written, obj.parent_path());
  if (!libraries.empty() || written.empty()) return libraries;
  const std::string path = obj.string();
  const fs::path fallback = path.substr(0, path.size() - 3) + "mtl";
  std::error_code refused;
  const bool fallback_exists = fs::is_regular_file(fallback, refused);
  if (warn) {
    warn(obj.string() + ": material library '" + written + "' not found; " +
         (fallback_exists ? "its materials are read from " + fallback.filename().string() + " instead"
                          : "the mesh keeps default materials"));
  }
  if (fallback_exists) libraries.push_back(fallback);
  return libraries;
}

}  // namespace

void check_obj_text(const fs::path& obj, const std::function<void(const std::string&)>& warn) {
  const TextLines text = assimp_lines(obj);
  std::string last_face, previous_face;
  for (const auto& [number, line] : text.lines) {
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
      for (const fs::path& library : libraries_read(trimmed(line.substr(6)), obj, warn)) check_mtl_text(library);
    }
  }
  // Only the very last line can be cut; a complete file may still lack its final newline.
  const bool last_line_is_face = !text.lines.empty() && starts_with_keyword(text.lines.back().second, "f");
  if (!text.ends_with_line_end && last_line_is_face && cut_short(last_face, previous_face)) {
    throw GeometryError(obj.string() + ": line " + std::to_string(text.lines.back().first) +
                        ": the file ends inside a face (cut short?): '" + last_face.substr(0, 80) + "'");
  }
}

}  // namespace auvnet::geometry
