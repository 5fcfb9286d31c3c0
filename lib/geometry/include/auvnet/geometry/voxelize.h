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
// trains on. Real meshes are seldom closed (game cars lack floors, have open wheel arches and
// windows), so a flood fill from outside would leak in and leave only the shell; instead a voxel is
// inside when the surface lies on both sides of it along most axes: in at least kSolidMinHits of
// the six axis directions (+x, -x, +y, ...) a voxel of the surface, thickened by one voxel, lies at
// it or beyond it. A car open underneath, or at a window, still has the surface in the other five
// directions; a concave place outside (under the body between the wheels) may be filled with it.
//   grid  a VoxelGrid; a voxel is occupied where channel 0 is above 0.5
// returns resolution^3 values, row-major as [x][y][z]: 1 for occupied voxels and for the voxels
//   the vote puts inside, less the one-voxel layer the thickening added outside, 0 elsewhere.
// Throws GeometryError when grid.values.size() != resolution^3 * kChannels.
constexpr int kSolidMinHits = 4;
std::vector<std::uint8_t> solid_occupancy(const VoxelGrid& grid);

}  // namespace auvnet::geometry
