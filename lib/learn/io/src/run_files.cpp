#include "run_files.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "auvnet/learn/error.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace auvnet::learn {

namespace {

// The key of `object` as what it must be; json's own get<>() would convert a float to an integer
// (undefined beyond the integer's range) and a negative integer to a huge unsigned one.
const json& key_of(const json& object, const char* key, const fs::path& file) {
  if (!object.is_object() || !object.contains(key)) throw LearnError(file.string() + ": no '" + key + "'");
  return object[key];
}

std::string text_of(const json& object, const char* key, const fs::path& file) {
  const json& value = key_of(object, key, file);
  if (!value.is_string()) throw LearnError(file.string() + ": '" + key + "' must be a string");
  return value.get<std::string>();
}

}  // namespace

RunSettings parse_run_settings(const std::string& text, const fs::path& file) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw LearnError(file.string() + ": malformed (" + e.what() + ")");
  }
  RunSettings s;
  s.dataset = text_of(j, "dataset", file);
  s.preset_name = text_of(j, "preset", file);
  const json& scale = key_of(j, "epochs_scale", file);
  if (!scale.is_number() || !std::isfinite(scale.get<double>()) || !(scale.get<double>() > 0)) {
    throw LearnError(file.string() + ": 'epochs_scale' must be a positive number");
  }
  s.epochs_scale = scale.get<double>();
  const json& seed = key_of(j, "seed", file);
  if (!seed.is_number_unsigned()) throw LearnError(file.string() + ": 'seed' must be an integer from 0 to 2^64 - 1");
  s.seed = seed.get<std::uint64_t>();
  if (j.contains("min_prior_steps")) {
    const json& steps = j["min_prior_steps"];
    if (!steps.is_number_unsigned() || steps.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<int>::max())) {
      throw LearnError(file.string() + ": 'min_prior_steps' must be an integer from 0");
    }
    s.min_prior_steps = steps.get<int>();
  }
  return s;
}

std::string kept_log_lines(const std::string& text, int epochs_done, const fs::path& log,
                           const std::function<void(const std::string&)>& say) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  std::string kept;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string problem;
    try {
      const json entry = json::parse(lines[i]);
      const json* epoch = entry.is_object() && entry.contains("epoch") ? &entry["epoch"] : nullptr;
      if (epoch == nullptr) {
        problem = "no 'epoch'";
      } else if (!epoch->is_number_unsigned() || epoch->get<std::uint64_t>() > std::numeric_limits<int>::max()) {
        problem = "'epoch' is not an integer from 0 up";
      } else if (epoch->get<int>() < epochs_done) {
        kept += lines[i] + "\n";
      }
    } catch (const json::exception& e) {
      problem = e.what();
    }
    if (problem.empty()) continue;
    if (i + 1 < lines.size()) {
      throw LearnError(log.string() + ": line " + std::to_string(i + 1) + " is not a log entry (" + problem + ")");
    }
    if (say) say("warning: " + log.string() + ": its last line is incomplete (the run was killed while writing it); dropped");
  }
  return kept;
}

}  // namespace auvnet::learn
