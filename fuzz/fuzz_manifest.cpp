// A dataset's manifest.json through read_manifest (dataset.cpp).
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/error.h"
#include "fuzz_support.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  fuzz::write_scratch("manifest.json", fuzz::as_text(data, size));
  try {
    geometry::read_manifest(fuzz::scratch_folder());
  } catch (const geometry::GeometryError&) {
  }
  return 0;
}
