#pragma once
// A collection through preprocess_shape: in parallel, resumable, shardable, and failing per shape
// (one bad file does not stop the others).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "auvnet/geometry/preprocess.h"

namespace auvnet::geometry {

// Shard i of n: the shapes whose position in the sorted collection is i modulo n.
struct Shard {
  int index = 0;
  int count = 1;
};

// "i/n" with 0 <= i < n. Throws GeometryError otherwise.
Shard parse_shard(const std::string& text);

std::vector<ShapeSource> select_shard(const std::vector<ShapeSource>& shapes, const Shard& shard);

enum class Outcome { processed, skipped, failed };

struct ShapeResult {
  ShapeSource source;
  Outcome outcome = Outcome::failed;
  std::string error;                  // why it failed
  std::vector<std::string> warnings;
  StageTimes times;
};

// Runs preprocess_shape over `shapes` with `jobs` (>= 1) worker threads. A shape whose file was
// made with the same settings and reads back whole is skipped. Temporary files left by a killed
// run are removed first. `on_done` is called once per shape, one call at a time, as shapes
// finish. Finally writes the dataset manifest.
//   returns one result per shape, in the order of `shapes`
std::vector<ShapeResult> preprocess_batch(const std::vector<ShapeSource>& shapes,
                                          const std::filesystem::path& dataset,
                                          const PreprocessSettings& settings, int jobs,
                                          const std::function<void(const ShapeResult&)>& on_done);

}  // namespace auvnet::geometry
