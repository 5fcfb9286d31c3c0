#include "auvnet/texture/new_shapes.h"

#include <cstdio>

#include "auvnet/common/stopwatch.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/preprocess_batch.h"
#include "auvnet/geometry/shape_mesh.h"
#include "auvnet/learn/error.h"
#include "auvnet/learn/io/fit_new_shapes.h"
#include "auvnet/texture/chart_frames.h"
#include "auvnet/texture/error.h"
#include "auvnet/texture/export_run.h"

namespace fs = std::filesystem;

namespace auvnet::texture {

namespace {

// The settings the run's dataset was made with (stored in its shapes), for the new meshes.
geometry::PreprocessSettings dataset_settings(const fs::path& dataset) {
  const std::vector<geometry::ManifestEntry> entries = geometry::read_manifest(dataset);
  if (entries.empty()) throw TextureError(dataset.string() + ": holds no shapes");
  geometry::PreprocessSettings settings =
      geometry::PreprocessSettings::from_json(geometry::read_shape(dataset / entries.front().file).settings);
  settings.texture.clear();  // the new meshes bring their own textures, or none
  return settings;
}

bool has_texture(const fs::path& mesh) {
  for (const geometry::Material& m : geometry::load_source_mesh(mesh, {}, [](const std::string&) {}).materials) {
    if (!m.texture.empty()) return true;
  }
  return false;
}

std::string epoch_line(const learn::EpochReport& r, int epochs) {
  char line[200];
  std::snprintf(line, sizeof line, "fit epoch %d/%d  color %.5f  normal %.5f  xyz %.5f  smooth %.6f  total %.5f  %.1f s",
                r.epoch + 1, epochs, r.color, r.normal, r.xyz, r.smooth, r.total, r.seconds);
  return line;
}

}  // namespace

NewShapesReport fit_new_shapes(const NewShapesOptions& o, const std::function<void(const std::string&)>& message) {
  auto say = [&](const std::string& text) {
    if (message) message(text);
  };
  if (o.meshes.empty()) throw TextureError("no meshes to fit");
  check_texture_options(o.texture);  // before the minutes of fitting, not after
  NewShapesReport report;
  Stopwatch clock;
  const fs::path dataset = o.out / "dataset", fit = o.out / "fit";
  try {
    const SurfaceMapper base(o.run, o.threads);
    std::vector<geometry::ShapeSource> sources;
    for (const fs::path& mesh : o.meshes) {
      sources.push_back({mesh.stem().string(), mesh});
      report.names.push_back(mesh.stem().string());
    }
    geometry::PreprocessSettings settings = dataset_settings(base.dataset());
    if (o.source) settings.source = *o.source;  // the new meshes may come in other axes than the run's
    const auto results = geometry::preprocess_batch(sources, dataset, settings, 1, {});
    report.textured = false;
    for (const geometry::ShapeResult& r : results) {
      if (r.outcome == geometry::Outcome::failed) throw TextureError(r.source.mesh.string() + ": " + r.error);
      for (const std::string& w : r.warnings) say(r.source.name + ": " + w);
      report.textured = report.textured || has_texture(r.source.mesh);
    }
    report.preprocess_seconds = clock.lap();

    learn::NewShapesFitOptions fitting;
    fitting.run = o.run;
    fitting.dataset = dataset;
    fitting.out = fit;
    fitting.epochs = o.epochs;
    fitting.copies = o.copies;
    fitting.textured = report.textured;
    fitting.seed = o.seed;
    learn::FitCallbacks callbacks;
    callbacks.message = say;
    callbacks.on_epoch = [&](const learn::EpochReport& r) { say(epoch_line(r, o.epochs)); };
    learn::fit_new_shapes(fitting, callbacks);
    report.fit_seconds = clock.lap();

    // The run's frames, not the fit's own: the same UV must land on the same texel as for the
    // training shapes. Fitted here when the run has none yet, but written only into the fit.
    const ChartFrames frames = fs::exists(chart_frames_file(o.run)) ? read_chart_frames(chart_frames_file(o.run))
                                                                    : fit_chart_frames(base, base.dataset());
    write_chart_frames(chart_frames_file(fit), frames);
  } catch (const geometry::GeometryError& e) {
    throw TextureError(e.what());
  } catch (const learn::LearnError& e) {
    throw TextureError(e.what());
  }

  ExportOptions exporting;
  exporting.run = fit;
  exporting.out = o.exports.empty() ? o.out / "export" : o.exports;
  exporting.shapes = report.names;
  exporting.texture = o.texture;
  exporting.threads = o.threads;
  ExportCallbacks callbacks;
  callbacks.message = say;
  callbacks.on_shape = [&](const ExportedShapeReport& r, size_t, size_t) {
    if (r.failure.empty()) say("exported " + r.name + " into " + (exporting.out / r.name).string());
  };
  for (const ExportedShapeReport& r : export_run(exporting, callbacks)) {
    if (!r.failure.empty()) throw TextureError(r.name + ": not exported: " + r.failure);
  }
  report.export_seconds = clock.lap();
  return report;
}

}  // namespace auvnet::texture
