#pragma once
// Where each chart's texture image lies in the run's UV space. One frame per chart for the whole
// run, so the same UV lands on the same texel for every shape: that is what makes the textures
// aligned and swappable.
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <vector>

#include "auvnet/texture/surface_mapper.h"

namespace auvnet::texture {

struct ChartFrames {
  // Per chart, the UV box that the chart's image covers: lo maps to texture (0, 0), hi to (1, 1).
  std::vector<Eigen::Vector2d> lo, hi;

  int charts() const { return static_cast<int>(lo.size()); }
  // UV of chart k to texture coordinates in [0, 1]^2 (clamped: an unseen shape may reach beyond).
  Eigen::Vector2d to_texture(int chart, const Eigen::Vector2d& uv) const;
};

// The frames of a run: over `points_per_shape` stored points of every shape of the run's dataset,
// each chart's UV bounding box (of the points the masker gives that chart), widened by `margin`
// of its size on every side. Throws TextureError naming the dataset.
ChartFrames fit_chart_frames(const SurfaceMapper& mapper, const std::filesystem::path& dataset,
                             int points_per_shape = 16384, double margin = 0.02,
                             const std::function<void(size_t, size_t)>& progress = {});

// RUN/chart_frames.json, made once by fit_chart_frames and reused by every later export, so a
// shape fitted after training gets the same frames as the training shapes.
std::filesystem::path chart_frames_file(const std::filesystem::path& run);

// Reads frames written by write_chart_frames. Throws TextureError naming the file.
ChartFrames read_chart_frames(const std::filesystem::path& file);
void write_chart_frames(const std::filesystem::path& file, const ChartFrames& frames);

// The run's frames: read from chart_frames_file(run) when present, else fitted on the run's
// dataset and written there.
ChartFrames run_chart_frames(const SurfaceMapper& mapper, const std::filesystem::path& run,
                             const std::function<void(size_t, size_t)>& progress = {});

}  // namespace auvnet::texture
