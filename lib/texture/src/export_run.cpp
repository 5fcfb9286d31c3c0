#include "auvnet/texture/export_run.h"

#include <algorithm>

#include "auvnet/common/names.h"
#include "auvnet/common/stopwatch.h"
#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/shape_mesh.h"
#include "auvnet/texture/aligned_shape.h"
#include "auvnet/texture/error.h"

namespace fs = std::filesystem;

namespace auvnet::texture {

std::vector<ExportedShapeReport> export_run(const ExportOptions& options, const ExportCallbacks& callbacks) {
  auto say = [&](const std::string& text) {
    if (callbacks.message) callbacks.message(text);
  };
  check_texture_options(options.texture);
  const SurfaceMapper mapper(options.run, options.threads);
  const fs::path dataset = options.dataset.empty() ? mapper.dataset() : options.dataset;
  std::vector<geometry::ManifestEntry> entries;
  try {
    entries = geometry::read_manifest(dataset);
  } catch (const geometry::GeometryError& e) {
    throw TextureError(e.what());
  }
  if (!options.shapes.empty()) {  // checked before the chart frames are fitted (that can take minutes)
    std::vector<std::string> names;
    for (const geometry::ManifestEntry& entry : entries) names.push_back(entry.name);
    const std::string problem = unknown_name_message(options.shapes, names, "shape", "the shapes of " + dataset.string());
    if (!problem.empty()) throw TextureError(problem);
    std::vector<geometry::ManifestEntry> chosen;
    for (const std::string& name : options.shapes) {
      chosen.push_back(*std::find_if(entries.begin(), entries.end(), [&](const auto& e) { return e.name == name; }));
    }
    entries = chosen;
  }
  // A killed export may have left the chart frames' temporary file in the run folder, which only
  // auv-fit --resume cleaned (a finished run is never resumed). Only dead writers' files go.
  for (const fs::path& stale : geometry::remove_stale_temporaries(options.run)) {
    say("removed " + stale.string() + ", left by a process that was killed while writing it");
  }
  if (!fs::exists(chart_frames_file(options.run))) say("fitting the chart frames on " + mapper.dataset().string());
  const ChartFrames frames = run_chart_frames(mapper, options.run);

  // A shape folder is renamed into place only once complete (export_files.h); a killed export
  // leaves its unfinished folder under a temporary name, removed here, and the shape is redone.
  for (const fs::path& stale : geometry::remove_stale_temporaries(options.out)) {
    say("removed " + stale.string() + ", left by an export that did not finish");
  }
  std::vector<ExportedShapeReport> reports;
  for (size_t i = 0; i < entries.size(); ++i) {
    const geometry::ManifestEntry& entry = entries[i];
    ExportedShapeReport report;
    report.name = entry.name;
    try {
      Stopwatch clock;
      const geometry::ShapeRecord record = geometry::read_shape(dataset / entry.file);
      const geometry::Mesh mesh = geometry::load_shape_mesh(record, [&](const std::string& w) { say(entry.name + ": " + w); });
      report.load_seconds = clock.lap();
      const AlignedShape shape = align_shape(mapper, frames, record.voxels, mesh, options.texture);
      report.map_seconds = clock.lap();
      write_aligned_shape(options.out / entry.name, shape, options.frame, record.transform);
      report.write_seconds = clock.lap();
      report.faces = static_cast<long>(shape.mesh.F.rows());
      report.texture_coordinates = static_cast<long>(shape.mesh.UV.rows());
      report.fold_free_seconds = shape.fold_free.seconds;
      for (const geometry::UntangleReport& chart : shape.fold_free.charts) {
        report.bad_faces_before += chart.bad_before;
        report.bad_faces_after += chart.bad_after;
      }
    } catch (const std::exception& e) {  // GeometryError, TextureError, LibTorch's c10::Error, bad_alloc
      report.failure = e.what();
    }
    reports.push_back(report);
    if (callbacks.on_shape) callbacks.on_shape(report, i + 1, entries.size());
  }
  return reports;
}

}  // namespace auvnet::texture
