#include "auvnet/texture/export_run.h"

#include "auvnet/common/stopwatch.h"
#include "auvnet/geometry/atomic_file.h"
#include "auvnet/texture/aligned_shape.h"
#include "auvnet/texture/error.h"
#include "dataset_shapes.h"

namespace fs = std::filesystem;

namespace auvnet::texture {

std::vector<ExportedShapeReport> export_run(const ExportOptions& options, const ExportCallbacks& callbacks) {
  auto say = [&](const std::string& text) {
    if (callbacks.message) callbacks.message(text);
  };
  check_texture_options(options.texture);
  const SurfaceMapper mapper(options.run, options.threads);
  const fs::path dataset = options.dataset.empty() ? mapper.dataset() : options.dataset;
  // Checked before the chart frames are fitted (that can take minutes).
  const std::vector<geometry::ManifestEntry> entries = dataset_entries(dataset, options.shapes);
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
  return for_each_shape<ExportedShapeReport>(
      dataset, entries, say, callbacks.on_shape,
      [&](const geometry::ShapeRecord& record, const geometry::Mesh& mesh, ExportedShapeReport& report) {
        Stopwatch clock;
        const AlignedShape shape = align_shape(mapper, frames, record.voxels, mesh, options.texture);
        report.map_seconds = clock.lap();
        write_aligned_shape(options.out / report.name, shape, options.frame, record.transform);
        report.write_seconds = clock.lap();
        report.faces = static_cast<long>(shape.mesh.F.rows());
        report.texture_coordinates = static_cast<long>(shape.mesh.UV.rows());
        report.fold_free_seconds = shape.fold_free.seconds;
        for (const geometry::UntangleReport& chart : shape.fold_free.charts) {
          report.bad_faces_before += chart.bad_before;
          report.bad_faces_after += chart.bad_after;
        }
      });
}

}  // namespace auvnet::texture
