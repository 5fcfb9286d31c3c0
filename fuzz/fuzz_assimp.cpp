// The other formats load_mesh takes (is_mesh_extension): the first byte picks the file name's
// extension, the rest is the file. Our code here is the scene conversion of import.cpp (node
// transforms, welding, winding against normals, materials); the readers are Assimp's, built
// without instrumentation, so libFuzzer is guided by our code alone and a fault inside Assimp
// shows only when it crashes outright.
#include <iterator>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/import.h"
#include "fuzz_support.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  // OBJ, PLY and glTF have fuzzers of their own.
  static const char* const kExtensions[] = {".off", ".stl", ".dae", ".fbx", ".ac", ".3ds", ".x3d", ".blend"};
  if (size == 0) return 0;
  const char* extension = kExtensions[data[0] % std::size(kExtensions)];
  geometry::ImportOptions options;
  options.warn = [](const std::string&) {};
  try {
    const auto file = fuzz::write_scratch(std::string("input") + extension, fuzz::as_text(data + 1, size - 1));
    fuzz::check_mesh_contract(geometry::load_mesh(file, options));
  } catch (const geometry::GeometryError&) {
  }
  return 0;
}
