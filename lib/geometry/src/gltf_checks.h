#pragma once
// Private to the importer: what Assimp's glTF 2.0 reader (Debian's 5.2.5) crashes on. It takes an
// embedded image's file extension from its mimeType after the '/', without looking whether there
// is one: "mimeType": "png" reads from address 1 (found by fuzz/gltf_fuzzer).
#include <filesystem>

namespace auvnet::geometry {

// Reads the glTF JSON (a .gltf file, or a .glb's JSON chunk). Throws GeometryError naming the
// file when an image's mimeType is not a "type/subtype" string. A file whose JSON cannot be found
// or parsed is left to Assimp, which refuses it with its own message.
void check_gltf_json(const std::filesystem::path& gltf);

}  // namespace auvnet::geometry
