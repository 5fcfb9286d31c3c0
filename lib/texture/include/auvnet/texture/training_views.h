#pragma once
// auv-svr render: every shape of a dataset seen through a fixed set of cameras, the images the
// single-view reconstruction network trains on (issue 22):
//   OUT/cameras.json       the cameras, in order: for each its view's file name, eye, target, up,
//                          fov_degrees, size and projection (Camera::projection(), 3 rows of 4)
//   OUT/NAME/view_NN.png   camera NN's view of shape NAME (render_view: RGBA, alpha 0 off the shape)
// The shape's mesh is its source mesh in the dataset's normalised frame (shape_mesh.h).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "auvnet/texture/camera.h"

namespace auvnet::texture {

struct TrainingViewOptions {
  std::filesystem::path dataset;
  std::filesystem::path out;
  std::vector<std::string> shapes;  // empty: all shapes of the dataset
  std::vector<Camera> cameras;      // e.g. view_ring(...)
};

struct RenderedShapeReport {
  std::string name;
  // Empty when the shape's views were written; else why not (the error's message). Its earlier
  // views, if any, are then left as they were.
  std::string failure;
  long faces = 0;
  double load_seconds = 0, render_seconds = 0, write_seconds = 0;
};

struct TrainingViewCallbacks {
  std::function<void(const std::string&)> message;  // progress and warnings
  std::function<void(const RenderedShapeReport&, size_t done, size_t total)> on_shape;
};

// VIEWS/NAME/view_NN.png's file name for camera `index` of `count`: NN has two digits, or as many
// as count - 1 needs.
std::string view_file_name(size_t index, size_t count);

// The cameras of a views folder, as write_training_views wrote them into VIEWS/cameras.json (camera
// K's view of shape NAME is VIEWS/NAME/view_file_name(K, count)). Throws TextureError naming the
// file when it is missing, unreadable or not such a list.
std::vector<Camera> read_training_cameras(const std::filesystem::path& views);

// Writes OUT/cameras.json, then each shape's folder whole (a folder renamed into place, like an
// export's); a shape that fails is reported (its `failure` set) and the others still rendered.
// `on_shape` is called for every shape. Temporary folders of a killed run in `out` are removed
// first. Throws TextureError before any shape is rendered for no cameras or a bad one, an
// unreadable dataset, an unknown shape name, or an OUT/cameras.json of other cameras (the views in
// one folder all come from the same cameras).
std::vector<RenderedShapeReport> write_training_views(const TrainingViewOptions& options,
                                                      const TrainingViewCallbacks& callbacks);

}  // namespace auvnet::texture
