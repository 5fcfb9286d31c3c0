// glTF 2.0 through load_mesh: GLB when the input starts with GLB's magic "glTF", else glTF JSON
// (buffers as data: URIs; a file URI names nothing in the scratch folder). Covers Assimp's glTF
// reader and our embedded-texture decoding (import.cpp, decode_embedded) over OpenCV.
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/import.h"
#include "fuzz_support.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string_view input = fuzz::as_text(data, size);
  const bool binary = input.substr(0, 4) == "glTF";
  geometry::ImportOptions options;
  options.warn = [](const std::string&) {};
  try {
    fuzz::check_mesh_contract(geometry::load_mesh(fuzz::write_scratch(binary ? "input.glb" : "input.gltf", input), options));
  } catch (const geometry::GeometryError&) {
  }
  return 0;
}
