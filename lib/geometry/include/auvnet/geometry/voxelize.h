#pragma once
// The encoder's input: a colored occupancy grid over the unit cube.
#include <vector>

#include "auvnet/geometry/point_cloud.h"

namespace auvnet::geometry {

struct VoxelGrid {
  int resolution = 0;
  // resolution^3 by 5, row-major as [x][y][z][channel]: occupancy (0 or 1), then the mean RGBA
  // of the points in the voxel (0 where empty). The reference's `voxel_color` layout.
  std::vector<float> values;

  static constexpr int kChannels = 5;
  float at(int x, int y, int z, int channel) const {
    return values[((static_cast<size_t>(x) * resolution + y) * resolution + z) * kChannels + channel];
  }
};

// Voxel of a point in [-0.5, 0.5]^3: floor((p + 0.5) * resolution), clamped to the grid.
Eigen::Vector3i voxel_of(const Eigen::Vector3f& point, int resolution);

// Bins the points into a resolution^3 grid over [-0.5, 0.5]^3 (points outside are clamped in).
VoxelGrid voxelize(const PointCloud& cloud, int resolution);

}  // namespace auvnet::geometry
