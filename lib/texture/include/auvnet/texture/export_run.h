#pragma once
// auv-export: every shape of a dataset (the run's own by default) with the run's aligned UVs and
// textures, written to OUT/NAME/ (export_files.h).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "auvnet/texture/chart_texture.h"
#include "auvnet/texture/export_files.h"

namespace auvnet::texture {

struct ExportOptions {
  std::filesystem::path run;
  std::filesystem::path dataset;  // empty: the run's
  std::filesystem::path out;
  std::vector<std::string> shapes;  // empty: all shapes of the dataset
  TextureOptions texture;
  ExportFrame frame = ExportFrame::normalised;
  int threads = 0;  // LibTorch's intra-op threads; 0: leave as is
};

struct ExportedShapeReport {
  std::string name;
  // Empty when the shape's files were written; else why not (the error's message). The shape's
  // earlier export, if any, is then left as it was.
  std::string failure;
  long faces = 0, texture_coordinates = 0;
  double load_seconds = 0, map_seconds = 0, write_seconds = 0;
  // The fold-free step (within map_seconds): its time, and the flipped or collapsed UV faces
  // before and after it (all 0 with the raw learned UVs).
  double fold_free_seconds = 0;
  long bad_faces_before = 0, bad_faces_after = 0;
};

struct ExportCallbacks {
  std::function<void(const std::string&)> message;  // progress and warnings
  std::function<void(const ExportedShapeReport&, size_t done, size_t total)> on_shape;
};

// Exports the shapes; a shape that fails is reported (its `failure` set) and the others still
// exported. `on_shape` is called for every shape, written or failed, and
// the result holds one report per shape. Temporary folders of an export killed earlier in
// `out` are removed first. Throws TextureError for bad options, a bad run, dataset or shape
// name, before any shape is exported.
std::vector<ExportedShapeReport> export_run(const ExportOptions& options, const ExportCallbacks& callbacks);

}  // namespace auvnet::texture
