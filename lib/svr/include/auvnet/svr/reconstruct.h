#pragma once
// auv-svr predict (supplementary Sec. 1.4, inference): one image -> the SVR network's shape code
// and chart images -> the implicit decoder's occupancy on a grid -> a mesh (geometry/isosurface.h)
// -> the run's masker and UV mapper on it with the predicted code (texture/aligned_shape.h's
// align_uvs) -> the predicted chart images as its textures, written like auv-export
// (export_files.h: OBJ + MTL, atlas, GLB). Or the predicted texture on a mesh the user already has.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "auvnet/geometry/frame.h"
#include "auvnet/texture/chart_texture.h"

namespace auvnet::svr {

struct ReconstructOptions {
  std::filesystem::path run;    // the trained run whose codes the SVR model predicts
  std::filesystem::path model;  // auv-svr train --out
  std::filesystem::path image;  // the input image (input_image.h: any size, grey, with or without alpha)
  std::filesystem::path out;    // the shape's export folder (replaced whole)
  // Empty: the predicted shape. Else this mesh gets the predicted texture, normalised like the
  // run's dataset (in `source` axes, or the dataset's), written back in its own frame.
  std::filesystem::path mesh;
  std::optional<geometry::Frame> source;
  int resolution = 64;  // the occupancy grid's resolution
  // Fold-free charts and their untangling (chart_texture.h); the size is the model's chart size.
  texture::TextureOptions texture;
  int threads = 0;  // LibTorch's intra-op threads; 0: leave as is
};

struct ReconstructReport {
  long vertices = 0, faces = 0;
  double predict_seconds = 0, mesh_seconds = 0, map_seconds = 0, write_seconds = 0;
};

// Throws SvrError naming the file or option that cannot be used (a model made for another run's
// codes or charts, an unreadable image or mesh, an empty predicted shape); `out` is then left as
// it was. `message` gets progress lines and warnings.
ReconstructReport reconstruct(const ReconstructOptions& options, const std::function<void(const std::string&)>& message);

}  // namespace auvnet::svr
