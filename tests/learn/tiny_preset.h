#pragma once
// A preset small enough that a whole run on two boxes takes a second or two (two stages of one
// epoch), and the datasets it expects, for the run-folder tests.
#include <filesystem>
#include <stdexcept>

#include "auvnet/geometry/preprocess_batch.h"
#include "auvnet/learn/io/fit.h"
#include "test_meshes.h"

namespace auvnet::test {

inline constexpr const char* kTinyPreset = R"(
[dataset]
up = "+y"
front = "+x"
prior = "shapenet-cars"
[model]
voxel_resolution = 16
encoder_channels = [4, 8]
encoder_features = 16
shape_code = 8
uv_mapper_width = 32
masker_width = 16
generators = [{ width = 32, bases = 8 }, { width = 16, bases = 4 }]
[training]
learning_rate = 1e-3
points_per_step = 512
smoothness_anchors = 64
checkpoint_every = 1
[[stages]]
epochs = 1
weights = { color = 1, normal = 0.1, xyz = 10, smooth = 10, prior = 1 }
[[stages]]
epochs = 1
weights = { color = 1, normal = 0.1, xyz = 1, smooth = 10, prior = 0 }
)";

// Every mesh below `meshes` preprocessed into `dataset` as kTinyPreset expects (16^3 voxels).
inline void preprocess_for_tiny_preset(const std::filesystem::path& meshes, const std::filesystem::path& dataset) {
  geometry::PreprocessSettings settings;
  settings.points = 2000;
  settings.voxel_resolution = 16;
  settings.prior = "shapenet-cars";
  geometry::preprocess_batch(geometry::find_shapes(meshes), dataset, settings, 1, {});
}

// DIR/data: two boxes (long, tall) preprocessed; DIR/tiny.toml: the preset. Returns the options of
// a fit of that preset on that dataset into DIR/run.
inline learn::FitOptions write_tiny_run_inputs(const ScratchDir& dir) {
  write_plain_obj(dir / "in/long.obj", box({0, 0, 0}, {3, 1, 1}));
  write_plain_obj(dir / "in/tall.obj", box({0, 0, 0}, {2, 1, 2}));
  preprocess_for_tiny_preset(dir / "in", dir / "data");
  write_file(dir / "tiny.toml", kTinyPreset);
  learn::FitOptions fit;
  fit.dataset = dir / "data";
  fit.run = dir / "run";
  fit.preset = (dir / "tiny.toml").string();
  return fit;
}

// write_tiny_run_inputs, then the fit (a second or two): returns DIR/run, trained. Throws when
// the fit does not finish.
inline std::filesystem::path fit_tiny_run(const ScratchDir& dir) {
  const learn::FitOptions run = write_tiny_run_inputs(dir);
  if (learn::fit(run, {}) != learn::FitResult::finished) throw std::runtime_error("the tiny run did not finish");
  return run.run;
}

}  // namespace auvnet::test
