// PLY through load_mesh: our header check (lib/geometry/src/ply_checks.cpp: element counts against
// the bytes that follow) and Assimp's ASCII and binary PLY readers behind it.
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/import.h"
#include "fuzz_support.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    fuzz::check_mesh_contract(geometry::load_mesh(fuzz::write_scratch("input.ply", fuzz::as_text(data, size))));
  } catch (const geometry::GeometryError&) {
  }
  return 0;
}
