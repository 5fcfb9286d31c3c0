#include "auvnet/geometry/voxelize.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "auvnet/geometry/error.h"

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

std::vector<std::uint8_t> solid_occupancy(const VoxelGrid& grid) {
  const int n = grid.resolution;
  const size_t cells = n > 0 ? static_cast<size_t>(n) * n * n : 0;
  if (n < 0 || grid.values.size() != cells * VoxelGrid::kChannels) {
    throw GeometryError("solid_occupancy: the grid has " + std::to_string(grid.values.size()) +
                        " values, not resolution^3 * " + std::to_string(VoxelGrid::kChannels) + " for resolution " +
                        std::to_string(n));
  }
  // Everything starts solid; the outside is carved away by a flood from the border's empty voxels,
  // with an explicit stack (a 128^3 grid would overflow the call stack of a recursive one).
  std::vector<std::uint8_t> solid(cells, 1);
  std::vector<Eigen::Vector3i> stack;
  auto carve = [&](const Eigen::Vector3i& v) {
    const size_t cell = (static_cast<size_t>(v.x()) * n + v.y()) * n + v.z();
    if (solid[cell] == 0 || grid.values[cell * VoxelGrid::kChannels] > 0.5f) return;  // done, or surface
    solid[cell] = 0;
    stack.push_back(v);
  };
  for (int x = 0; x < n; ++x) {
    for (int y = 0; y < n; ++y) {
      for (int z = 0; z < n; ++z) {
        if (std::min({x, y, z}) == 0 || std::max({x, y, z}) == n - 1) carve({x, y, z});
      }
    }
  }
  while (!stack.empty()) {
    const Eigen::Vector3i v = stack.back();
    stack.pop_back();
    for (int axis = 0; axis < 3; ++axis) {
      for (int step : {-1, 1}) {
        Eigen::Vector3i next = v;
        next[axis] += step;
        if (next[axis] >= 0 && next[axis] < n) carve(next);
      }
    }
  }
  return solid;
}

}  // namespace auvnet::geometry
