#include "auvnet/texture/chart_frames.h"

#include <algorithm>

#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/error.h"
#include "auvnet/texture/error.h"

namespace fs = std::filesystem;

namespace auvnet::texture {

ChartFrames fit_chart_frames(const SurfaceMapper& mapper, const fs::path& dataset, int points_per_shape, double margin,
                             const std::function<void(size_t, size_t)>& progress) {
  const int charts = mapper.charts();
  ChartFrames frames;
  frames.lo.assign(charts, Eigen::Vector2d::Constant(INFINITY));
  frames.hi.assign(charts, Eigen::Vector2d::Constant(-INFINITY));
  try {
    const std::vector<geometry::ManifestEntry> entries = geometry::read_manifest(dataset);
    for (size_t s = 0; s < entries.size(); ++s) {
      const geometry::ShapeRecord record = geometry::read_shape(dataset / entries[s].file);
      // The stored points are in random order already, so the first ones are a fair sample.
      const Eigen::Index n = std::min<Eigen::Index>(points_per_shape, record.cloud.size());
      const SurfaceMaps maps = mapper.map(record.voxels, record.cloud.points.topRows(n).cast<double>(),
                                          record.cloud.normals.topRows(n).cast<double>());
      const Eigen::VectorXi chart = chart_of(maps.masks);
      for (Eigen::Index i = 0; i < n; ++i) {
        frames.lo[chart[i]] = frames.lo[chart[i]].cwiseMin(maps.uv.row(i).transpose());
        frames.hi[chart[i]] = frames.hi[chart[i]].cwiseMax(maps.uv.row(i).transpose());
      }
      if (progress) progress(s + 1, entries.size());
    }
  } catch (const geometry::GeometryError& e) {
    throw TextureError(e.what());
  }
  for (int k = 0; k < charts; ++k) {
    if (!(frames.hi[k].array() > frames.lo[k].array()).all()) {
      // No training point chose this chart (or all chose one UV): its image covers a unit box.
      const Eigen::Vector2d centre = frames.lo[k].allFinite() ? frames.lo[k] : Eigen::Vector2d::Zero();
      frames.lo[k] = centre.array() - 0.5;
      frames.hi[k] = centre.array() + 0.5;
    }
    const Eigen::Vector2d pad = margin * (frames.hi[k] - frames.lo[k]);
    frames.lo[k] -= pad;
    frames.hi[k] += pad;
  }
  return frames;
}

ChartFrames run_chart_frames(const SurfaceMapper& mapper, const fs::path& run,
                             const std::function<void(size_t, size_t)>& progress) {
  const fs::path file = chart_frames_file(run);
  if (fs::exists(file)) {
    ChartFrames frames = read_chart_frames(file);
    if (frames.charts() != mapper.charts()) {
      throw TextureError(file.string() + ": has " + std::to_string(frames.charts()) + " charts, the run's model " +
                         std::to_string(mapper.charts()));
    }
    return frames;
  }
  ChartFrames frames = fit_chart_frames(mapper, mapper.dataset(), 16384, 0.02, progress);
  write_chart_frames(file, frames);
  return frames;
}

}  // namespace auvnet::texture
