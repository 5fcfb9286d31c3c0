// A whole preset (TOML) through parse_learn_preset (lib/learn/io/src/preset_file.cpp): every key
// of [model], [training] and [[stages]] with its type and range, then the model's and the
// schedule's own validation.
#include "auvnet/learn/error.h"
#include "auvnet/learn/io/preset_file.h"
#include "fuzz_support.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    const learn::LearnPreset preset = learn::parse_learn_preset(std::string(fuzz::as_text(data, size)), "preset.toml");
    if (preset.schedule.stages.empty()) fuzz::broken_contract("a preset without stages");
  } catch (const learn::LearnError&) {
  }
  return 0;
}
