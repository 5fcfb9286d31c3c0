// A preset's [dataset] table (TOML) through load_dataset_preset (dataset_preset.cpp): keys, types,
// axis names and the prior's name.
#include "auvnet/geometry/dataset_preset.h"
#include "auvnet/geometry/error.h"
#include "fuzz_support.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    geometry::load_dataset_preset(fuzz::write_scratch("preset.toml", fuzz::as_text(data, size)).string());
  } catch (const geometry::GeometryError&) {
  }
  return 0;
}
