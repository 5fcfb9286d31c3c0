#pragma once
// The shapes of a dataset that a job of this layer works through one by one (auv-export, auv-svr
// render): which ones, checked before any work starts so that a typo is reported at once, and the
// loop that loads each one's mesh and keeps going past a shape that fails.
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "auvnet/common/stopwatch.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/shape_mesh.h"

namespace auvnet::texture {

// The manifest's entries of `shapes`, in that order, or all of them when `shapes` is empty.
// Throws TextureError for a missing or malformed manifest, or a name that is not in it.
std::vector<geometry::ManifestEntry> dataset_entries(const std::filesystem::path& dataset,
                                                     const std::vector<std::string>& shapes);

// For each entry: its record and mesh in the normalised frame (warnings to say("NAME: ...")),
// then work(record, mesh, report). Report has name, failure and load_seconds, set here; an
// exception from the loading or the work becomes the shape's failure and the next shape goes on.
// on_shape(report, done, total) after each shape, when set. Returns one report per entry.
template <typename Report, typename Say, typename OnShape, typename Work>
std::vector<Report> for_each_shape(const std::filesystem::path& dataset,
                                   const std::vector<geometry::ManifestEntry>& entries, const Say& say,
                                   const OnShape& on_shape, const Work& work) {
  std::vector<Report> reports;
  for (size_t i = 0; i < entries.size(); ++i) {
    const geometry::ManifestEntry& entry = entries[i];
    Report report;
    report.name = entry.name;
    try {
      Stopwatch clock;
      const geometry::ShapeRecord record = geometry::read_shape(dataset / entry.file);
      const geometry::Mesh mesh =
          geometry::load_shape_mesh(record, [&](const std::string& w) { say(entry.name + ": " + w); });
      report.load_seconds = clock.lap();
      work(record, mesh, report);
    } catch (const std::exception& e) {  // GeometryError, TextureError, LibTorch's c10::Error, OpenCV's, bad_alloc
      report.failure = e.what();
    }
    reports.push_back(report);
    if (on_shape) on_shape(report, i + 1, entries.size());
  }
  return reports;
}

}  // namespace auvnet::texture
