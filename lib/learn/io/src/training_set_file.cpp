#include "auvnet/learn/io/training_set_file.h"

#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/error.h"
#include "auvnet/learn/error.h"

namespace fs = std::filesystem;

namespace auvnet::learn {

namespace {

// A row-major Eigen matrix as a [rows, cols] tensor that owns its data.
template <typename Matrix>
torch::Tensor tensor_of(const Matrix& m, torch::ScalarType type) {
  return torch::from_blob(const_cast<typename Matrix::Scalar*>(m.data()), {m.rows(), m.cols()}, type).clone();
}

}  // namespace

TrainingShape to_training_shape(const geometry::ShapeRecord& r) {
  TrainingShape s;
  s.name = r.name;
  s.points = tensor_of(r.cloud.points, torch::kFloat32);
  s.normals = tensor_of(r.cloud.normals, torch::kFloat32);
  s.colors = tensor_of(r.cloud.colors, torch::kFloat32).slice(1, 0, 3).contiguous();
  const int64_t res = r.voxels.resolution;
  s.voxels = torch::from_blob(const_cast<float*>(r.voxels.values.data()), {res, res, res, 5}, torch::kFloat32)
                 .permute({3, 0, 1, 2}).contiguous();  // channels first, as the reference reader does
  s.neighbours = tensor_of(r.neighbours.indices, torch::kInt32).to(torch::kInt64);
  s.neighbour_counts = torch::from_blob(const_cast<int*>(r.neighbours.counts.data()), {r.neighbours.counts.size()},
                                        torch::kInt32).to(torch::kFloat32);
  if (!r.prior.empty()) {
    s.prior_masks = tensor_of(r.prior_targets.masks, torch::kFloat32);
    s.prior_uv = tensor_of(r.prior_targets.uv, torch::kFloat32);
  }
  return s;
}

std::vector<TrainingShape> load_training_set(const fs::path& dataset, const std::function<void(size_t, size_t)>& progress) {
  try {
    const std::vector<geometry::ManifestEntry> entries = geometry::read_manifest(dataset);
    if (entries.empty()) throw LearnError(dataset.string() + ": the dataset holds no shapes");
    std::vector<TrainingShape> shapes;
    for (const geometry::ManifestEntry& entry : entries) {
      shapes.push_back(to_training_shape(geometry::read_shape(dataset / entry.file)));
      if (progress) progress(shapes.size(), entries.size());
    }
    return shapes;
  } catch (const geometry::GeometryError& e) {
    throw LearnError(e.what());
  }
}

void check_training_set(const std::vector<TrainingShape>& shapes, const ModelOptions& model, const fs::path& dataset) {
  for (const TrainingShape& s : shapes) {
    const std::string where = dataset.string() + ": shape '" + s.name + "': ";
    if (s.voxels.size(1) != model.voxel_resolution) {
      throw LearnError(where + "voxel grid " + std::to_string(s.voxels.size(1)) + "^3, the preset's model expects " +
                       std::to_string(model.voxel_resolution) + "^3 (preprocess with --voxels " +
                       std::to_string(model.voxel_resolution) + ")");
    }
    if (s.prior_masks.defined() && s.prior_masks.size(1) != model.charts()) {
      throw LearnError(where + "prior targets for " + std::to_string(s.prior_masks.size(1)) + " charts, the preset's model has " +
                       std::to_string(model.charts()) + " (preprocess with the preset's prior)");
    }
  }
}

}  // namespace auvnet::learn
