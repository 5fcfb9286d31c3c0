#pragma once
// auv-synth's work around a texture model: the training set it reads, and the samples it writes,
// each put on exported shapes (their own aligned UVs: a texture of the category fits them all).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "auvnet/geometry/mesh.h"
#include "auvnet/synth/texture_model.h"
#include "auvnet/synth/texture_set.h"

namespace auvnet::synth {

// Where the training textures come from: an auv-export folder (one texture per shape, its charts
// stitched) or a folder of aligned images (auv-align2d's aligned faces); exactly one is set.
struct TextureSource {
  std::filesystem::path exports;
  std::filesystem::path images;
};

// The set of `source` with charts of side `chart_size`, blurred by `blur_sigma`. Throws SynthError
// when neither or both folders are given, or as read_exported_textures/read_image_folder.
TextureSet read_texture_source(const TextureSource& source, int chart_size, double blur_sigma);

// `set` without the textures named in `names` (held out of training, to measure on). Throws
// SynthError naming a name the set does not hold, or when fewer than 2 textures would be left.
TextureSet leave_out(const TextureSet& set, const std::vector<std::string>& names);

// Shape `shape`'s exported mesh (EXPORTS/shape/model.obj) in `texture` ([3, H, W] in [0, 1], laid
// out as `model`'s textures): each chart image takes the texture's colours, scaled to the size of
// the shape's exported chart image, and keeps that image's alpha (where the shape's surface maps).
// Throws SynthError naming the missing or unreadable file, or a chart count that differs.
geometry::Mesh dress_shape(const std::filesystem::path& exports, const std::string& shape, const torch::Tensor& texture,
                           const TextureModel& model);

struct SampleOptions {
  TextureSource source;             // the shapes that wear the samples (exports), and the textures
                                    // `between` names; with images only, textures are not put on shapes
  std::filesystem::path out;
  std::vector<std::string> shapes;  // exported shapes to dress; empty: the first 5
  int count = 8;
  std::uint64_t seed = 0;
  std::vector<std::string> between;  // two training textures the interpolation strip joins; empty: none
  int interpolation_steps = 7;
  int cell = 192;            // side in pixels of one rendered view or texture in the sheets
  double blur_sigma = 1.0;   // as the model was trained, for reading the `between` textures
};

// Writes into OUT: textures/sample-K.png (each sample's stitched charts), with exports SHAPE/sample-K/
// (model.obj, model.mtl, chart-K.png, model.glb), sheet.png (rows: shapes, columns: samples; the
// textures themselves without exports) and, with `between`, interpolation.png (the textures on
// the way, and with exports the first shape wearing them) and index.html (every sample turnable on
// the first shape, and the sheets; texture/results_page.h). Each file is written atomically.
// Throws SynthError for bad options (unknown shapes, count < 1) before anything is written.
void write_samples(const TextureModel& model, const SampleOptions& options,
                   const std::function<void(const std::string&)>& message);

}  // namespace auvnet::synth
