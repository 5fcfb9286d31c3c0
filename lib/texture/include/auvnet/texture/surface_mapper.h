#pragma once
// A trained run applied to surfaces: which chart a surface point belongs to (the masker) and where
// it lands in UV space (the UV mapper), for one shape at a time (its voxel grid gives its code).
#include <Eigen/Core>
#include <filesystem>
#include <memory>

#include "auvnet/geometry/voxelize.h"

namespace auvnet::texture {

enum class Wanted { uv, masks, both };

struct SurfaceMaps {
  Eigen::MatrixXd uv;     // #P by 2 UV mapper output (the run's own UV space, not yet in [0, 1])
  Eigen::MatrixXf masks;  // #P by charts soft chart masks (rows sum to one)
  // (each 0 rows when not wanted)
};

class SurfaceMapper {
 public:
  // Loads RUN (learn_io's trained_model.h) for inference on the CPU with `threads` intra-op
  // threads (0: leave LibTorch's setting). Throws TextureError naming the file and the problem.
  explicit SurfaceMapper(const std::filesystem::path& run, int threads = 0);
  ~SurfaceMapper();
  SurfaceMapper(SurfaceMapper&&) noexcept;

  int charts() const;
  const std::filesystem::path& dataset() const;  // the dataset the run was trained on

  // The maps of points of one shape, encoded from its voxel grid.
  //   points, normals  #P by 3 in the dataset's normalised frame, unit normals (unused for uv)
  SurfaceMaps map(const geometry::VoxelGrid& voxels, const Eigen::MatrixXd& points, const Eigen::MatrixXd& normals,
                  Wanted wanted = Wanted::both) const;

 private:
  struct Model;
  std::unique_ptr<Model> model_;
};

// The chart of each row of `masks`: the index of its largest mask.
Eigen::VectorXi chart_of(const Eigen::MatrixXf& masks);

}  // namespace auvnet::texture
