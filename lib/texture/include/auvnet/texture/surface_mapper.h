#pragma once
// A trained run applied to surfaces: which chart a surface point belongs to (the masker) and where
// it lands in UV space (the UV mapper), for one shape at a time (its voxel grid gives its code, or
// the code comes from elsewhere: auv-svr predicts it from an image).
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

  int code_size() const;  // the shape code's width

  // The encoder's shape code z of one shape, from its voxel grid.
  Eigen::VectorXf code(const geometry::VoxelGrid& voxels) const;

  // The maps of points of the shape with shape code `code` (code_size() values).
  //   points, normals  #P by 3 in the dataset's normalised frame, unit normals (unused for uv)
  SurfaceMaps map(const Eigen::VectorXf& code, const Eigen::MatrixXd& points, const Eigen::MatrixXd& normals,
                  Wanted wanted = Wanted::both) const;
  // The same for a shape encoded from its voxel grid.
  SurfaceMaps map(const geometry::VoxelGrid& voxels, const Eigen::MatrixXd& points, const Eigen::MatrixXd& normals,
                  Wanted wanted = Wanted::both) const {
    return map(code(voxels), points, normals, wanted);
  }

 private:
  struct Model;
  std::unique_ptr<Model> model_;
};

// The chart of each row of `masks`: the index of its largest mask.
Eigen::VectorXi chart_of(const Eigen::MatrixXf& masks);

}  // namespace auvnet::texture
