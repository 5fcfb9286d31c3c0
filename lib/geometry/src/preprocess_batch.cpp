#include "auvnet/geometry/preprocess_batch.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/error.h"

namespace auvnet::geometry {

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  Shard shard;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    size_t used = 0;
    shard.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing text");
    const std::string count = text.substr(slash + 1);
    shard.count = std::stoi(count, &used);
    if (used != count.size()) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw GeometryError("shard '" + text + "': expected i/n, e.g. 0/4");
  }
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw GeometryError("shard '" + text + "': need 0 <= i < n");
  }
  return shard;
}

std::vector<ShapeSource> select_shard(const std::vector<ShapeSource>& shapes, const Shard& shard) {
  std::vector<ShapeSource> selected;
  for (size_t i = static_cast<size_t>(shard.index); i < shapes.size(); i += static_cast<size_t>(shard.count)) {
    selected.push_back(shapes[i]);
  }
  return selected;
}

namespace {

// A shape file counts as done only when it was made with these settings and reads back whole:
// the settings attribute alone says nothing of a dataset lost or damaged since.
bool is_complete(const std::filesystem::path& file, const std::string& settings_json) {
  if (read_shape_settings(file) != settings_json) return false;
  try {
    read_shape(file);
    return true;
  } catch (const GeometryError&) {
    return false;
  }
}

// A killed run leaves its temporary files beside the shape files; no later run would replace them.
void remove_stale_files(const std::filesystem::path& dataset) {
  remove_stale_temporaries(dataset);
  std::error_code error;
  if (!std::filesystem::is_directory(dataset / "shapes", error)) return;
  for (const auto& folder : std::filesystem::directory_iterator(dataset / "shapes", error)) {
    remove_stale_temporaries(folder.path());
  }
}

ShapeResult run_one(const ShapeSource& source, const std::filesystem::path& dataset,
                    const PreprocessSettings& settings, const std::string& settings_json) {
  ShapeResult result;
  result.source = source;
  if (is_complete(shape_file(dataset, source.name), settings_json)) {
    result.outcome = Outcome::skipped;
    return result;
  }
  try {
    result.times = preprocess_shape(source, dataset, settings,
                                    [&](const std::string& warning) { result.warnings.push_back(warning); });
    result.outcome = Outcome::processed;
  } catch (const std::exception& e) {  // GeometryError, and also bad_alloc on a huge mesh
    result.outcome = Outcome::failed;
    result.error = e.what();
  }
  return result;
}

}  // namespace

std::vector<ShapeResult> preprocess_batch(const std::vector<ShapeSource>& shapes,
                                          const std::filesystem::path& dataset,
                                          const PreprocessSettings& settings, int jobs,
                                          const std::function<void(const ShapeResult&)>& on_done) {
  const std::string settings_json = settings.to_json();  // validates before any work starts
  if (jobs < 1) throw GeometryError("the job count must be at least 1, not " + std::to_string(jobs));
  remove_stale_files(dataset);
  std::vector<ShapeResult> results(shapes.size());
  std::atomic<size_t> next{0};
  std::mutex report;
  auto worker = [&] {
    for (size_t i = next++; i < shapes.size(); i = next++) {
      results[i] = run_one(shapes[i], dataset, settings, settings_json);
      const std::lock_guard<std::mutex> lock(report);
      if (on_done) on_done(results[i]);
    }
  };
  const int threads = std::clamp<int>(jobs, 1, static_cast<int>(std::max<size_t>(shapes.size(), 1)));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& thread : pool) thread.join();
  write_manifest(dataset, settings_json);
  return results;
}

}  // namespace auvnet::geometry
