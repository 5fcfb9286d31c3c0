#include "auvnet/geometry/voxelize.h"

#include <algorithm>
#include <cmath>

namespace auvnet::geometry {

Eigen::Vector3i voxel_of(const Eigen::Vector3f& point, int resolution) {
  Eigen::Vector3i cell;
  for (int k = 0; k < 3; ++k) {
    const int i = static_cast<int>(std::floor((point[k] + 0.5f) * static_cast<float>(resolution)));
    cell[k] = std::clamp(i, 0, resolution - 1);
  }
  return cell;
}

VoxelGrid voxelize(const PointCloud& cloud, int resolution) {
  VoxelGrid grid;
  grid.resolution = resolution;
  const size_t cells = static_cast<size_t>(resolution) * resolution * resolution;
  grid.values.assign(cells * VoxelGrid::kChannels, 0.0f);
  std::vector<int> counts(cells, 0);
  std::vector<double> sums(cells * 4, 0.0);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3i v = voxel_of(cloud.points.row(i).transpose(), resolution);
    const size_t cell = (static_cast<size_t>(v.x()) * resolution + v.y()) * resolution + v.z();
    ++counts[cell];
    for (int c = 0; c < 4; ++c) sums[cell * 4 + c] += cloud.colors(i, c);
  }
  for (size_t cell = 0; cell < cells; ++cell) {
    if (counts[cell] == 0) continue;
    float* out = &grid.values[cell * VoxelGrid::kChannels];
    out[0] = 1.0f;
    for (int c = 0; c < 4; ++c) out[1 + c] = static_cast<float>(sums[cell * 4 + c] / counts[cell]);
  }
  return grid;
}

}  // namespace auvnet::geometry
