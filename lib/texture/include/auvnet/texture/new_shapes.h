#pragma once
// Aligned UVs for meshes outside a run's training set, ready for texture transfer: each mesh is
// preprocessed like the run's dataset, fitted to the run (learn_io's fit_new_shapes: the run's
// last stage goes on with the texture basis fixed; without a texture, without the colour loss)
// and exported with the run's own chart frames, so the run's chart images fit it.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "auvnet/geometry/frame.h"
#include "auvnet/texture/chart_texture.h"

namespace auvnet::texture {

struct NewShapesOptions {
  std::vector<std::filesystem::path> meshes;  // named by file stem
  std::filesystem::path run;                  // the trained run (only read)
  std::filesystem::path out;                  // OUT/dataset (preprocessed), OUT/fit (the fit's run)
  std::filesystem::path exports;              // NAME/ export folders go here; empty: OUT/export
  std::optional<geometry::Frame> source;      // the meshes' axes; none: those of the run's dataset
  int epochs = 10;                            // of the run's last stage
  int copies = 0;                             // see learn_io's NewShapesFitOptions
  TextureOptions texture;
  int threads = 0;                            // LibTorch's intra-op threads; 0: leave as is
  std::uint64_t seed = 0;
};

struct NewShapesReport {
  std::vector<std::string> names;
  bool textured = true;                       // whether any new mesh had a texture
  double preprocess_seconds = 0, fit_seconds = 0, export_seconds = 0;
};

// Throws TextureError (or the lower layers' errors, rethrown as TextureError) naming the run,
// mesh or folder that cannot be used. `message` gets progress lines.
NewShapesReport fit_new_shapes(const NewShapesOptions& options, const std::function<void(const std::string&)>& message);

}  // namespace auvnet::texture
