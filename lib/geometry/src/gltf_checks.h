#pragma once
// Private to the importer: what Assimp's glTF 2.0 reader (Debian's 5.2.5) crashes on. It takes an
// embedded image's file extension from its mimeType after the '/', without looking whether there
// is one: "mimeType": "png" reads from address 1 (found by fuzz/gltf_fuzzer).
#include <filesystem>

namespace auvnet::geometry {

// Reads the glTF JSON (a .gltf file, or a .glb's JSON chunk). Throws GeometryError naming the
// file when the bytes are neither a GLB nor a JSON object (Assimp would pass them to another of
// its readers, and some overrun their buffers), when that JSON is not valid (Assimp's parser takes
// invalid UTF-8, and the check below would not see what it reads) or when an image's mimeType is
// not a "type/subtype" string.
void check_gltf_json(const std::filesystem::path& gltf);

}  // namespace auvnet::geometry
