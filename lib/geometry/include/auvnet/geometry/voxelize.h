#pragma once
// The encoder's input: a colored occupancy grid over the unit cube.
#include <cstdint>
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

// The filled solid behind a grid of surface voxels: the inside/outside labels an occupancy network
// trains on.
//   grid  a VoxelGrid; a voxel is occupied where channel 0 is above 0.5
// returns resolution^3 values, row-major as [x][y][z]: 1 for occupied voxels and for empty ones
//   enclosed by them (not reachable from the grid's border through 6-connected empty voxels), 0
//   elsewhere. A surface with a hole of even one missing voxel lets the outside in and gives just
//   its shell (voxels that meet only along an edge or at a corner still close it).
// Throws GeometryError when grid.values.size() != resolution^3 * kChannels.
std::vector<std::uint8_t> solid_occupancy(const VoxelGrid& grid);

}  // namespace auvnet::geometry
