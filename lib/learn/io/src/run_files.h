#pragma once
// Private to learn_io: the run folder's own text files as they are read back, RUN/run.json (the
// run's settings: on resume, and by the tools that load a trained run) and RUN/losses.jsonl (one
// JSON line per epoch: trimmed to the checkpoint's epochs on resume). Apart from fit.cpp, so
// that the readers build without Torch and fuzz/ fuzzes them.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace auvnet::learn {

struct RunSettings {
  std::filesystem::path dataset;
  std::string preset_name;
  double epochs_scale = 1;
  std::uint64_t seed = 0;
  int min_prior_steps = -1;  // auv-fit --min-prior-steps, kept for resume; -1: the preset's
};

// run.json's text. Throws LearnError naming `file` and the key that is missing or of the wrong
// type or range (epochs_scale must be positive and finite, seed an integer from 0 to 2^64 - 1,
// the optional min_prior_steps an integer from 0).
RunSettings parse_run_settings(const std::string& text, const std::filesystem::path& file);

// The lines of losses.jsonl (`text`) whose epoch is before `epochs_done`. A torn last line (a
// process killed while appending) is dropped with a warning through `say`; a damaged line before
// it, or an epoch that is not an integer from 0 up, throws LearnError naming `log` and the line.
std::string kept_log_lines(const std::string& text, int epochs_done, const std::filesystem::path& log,
                           const std::function<void(const std::string&)>& say);

}  // namespace auvnet::learn
