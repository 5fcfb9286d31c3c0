#include "gltf_checks.h"

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "auvnet/geometry/error.h"

namespace fs = std::filesystem;

namespace auvnet::geometry {

namespace {

std::uint32_t little_endian_u32(const std::string& bytes, size_t at) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i) value = value << 8 | static_cast<unsigned char>(bytes[at + static_cast<size_t>(i)]);
  return value;
}

// The JSON text: the whole .gltf, or a .glb's first chunk when it is the JSON chunk (glTF 2.0
// specification, "Binary glTF Layout": a 12-byte header, then chunks of length, type, data).
std::string json_text(const std::string& bytes) {
  if (bytes.compare(0, 4, "glTF") != 0) return bytes;
  constexpr std::uint32_t kJsonChunk = 0x4E4F534A;
  if (bytes.size() < 20 || little_endian_u32(bytes, 16) != kJsonChunk) return {};
  const std::uint32_t length = little_endian_u32(bytes, 12);
  return length <= bytes.size() - 20 ? bytes.substr(20, length) : std::string();
}

}  // namespace

void check_gltf_json(const fs::path& gltf) {
  std::ifstream in(gltf, std::ios::binary);
  if (!in) throw GeometryError(gltf.string() + ": cannot read");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string text = json_text(bytes);
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // JSON that Assimp's lenient parser would still take (invalid UTF-8, fuzz/regressions/gltf)
    // escapes the checks below, so it is refused: the glTF specification requires valid UTF-8
    // JSON. Bytes that are no glTF at all are refused too: Assimp would hand them to whichever of
    // its readers claims them, and some overrun their buffers on a few bytes (fuzz/regressions/gltf).
    const size_t first = text.find_first_not_of(" \t\r\n");
    if (bytes.compare(0, 4, "glTF") == 0 || (first != std::string::npos && text[first] == '{')) {
      throw GeometryError(gltf.string() + ": its glTF JSON is not valid (" + e.what() + ")");
    }
    throw GeometryError(gltf.string() + ": not glTF: neither a GLB (which starts with \"glTF\") nor glTF JSON (an object)");
  }
  if (!document.is_object()) {
    throw GeometryError(gltf.string() + ": not glTF: its JSON is " + std::string(document.type_name()) + ", not an object");
  }
  if (!document.contains("images") || !document["images"].is_array()) return;
  const nlohmann::json& images = document["images"];
  for (size_t i = 0; i < images.size(); ++i) {
    if (!images[i].is_object() || !images[i].contains("mimeType")) continue;
    const nlohmann::json& type = images[i]["mimeType"];
    const std::string text = type.is_string() ? type.get<std::string>() : std::string();
    const size_t slash = text.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) {
      throw GeometryError(gltf.string() + ": image " + std::to_string(i) + " has the mimeType " + type.dump() +
                          ", not a type/subtype such as \"image/png\"");
    }
  }
}

}  // namespace auvnet::geometry
