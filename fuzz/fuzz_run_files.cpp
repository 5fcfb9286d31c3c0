// A run folder's text files as a resumed fit and the later tools read them
// (lib/learn/io/src/run_files.cpp): the first byte picks RUN/run.json (parse_run_settings) or
// RUN/losses.jsonl (kept_log_lines, with the epoch count in the second byte); the rest is the file.
#include "auvnet/learn/error.h"
#include "fuzz_support.h"
#include "run_files.h"

using namespace auvnet;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const std::string text(fuzz::as_text(data + 2, size - 2));
  try {
    if (data[0] % 2 == 0) {
      const learn::RunSettings s = learn::parse_run_settings(text, "run.json");
      if (!(s.epochs_scale > 0)) fuzz::broken_contract("an epochs_scale that is not positive");
    } else {
      const int epochs_done = data[1];
      const std::string kept = learn::kept_log_lines(text, epochs_done, "losses.jsonl", {});
      if (kept.size() > text.size() + 1) fuzz::broken_contract("more log than was read");
    }
  } catch (const learn::LearnError&) {
  }
  return 0;
}
