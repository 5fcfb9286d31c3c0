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

namespace {

// `mask` grown by its 6-neighbours; places beyond the grid count as `beyond`.
std::vector<std::uint8_t> grown(const std::vector<std::uint8_t>& mask, int n, bool beyond) {
  std::vector<std::uint8_t> out = mask;
  const size_t strides[3] = {static_cast<size_t>(n) * n, static_cast<size_t>(n), 1};
  for (size_t cell = 0; cell < mask.size(); ++cell) {
    if (out[cell]) continue;
    for (int axis = 0; axis < 3 && !out[cell]; ++axis) {
      const int coordinate = static_cast<int>(cell / strides[axis] % n);
      const bool below = coordinate > 0 ? mask[cell - strides[axis]] != 0 : beyond;
      const bool above = coordinate < n - 1 ? mask[cell + strides[axis]] != 0 : beyond;
      out[cell] = below || above;
    }
  }
  return out;
}

// For each voxel, in how many of the six axis directions a voxel of `mask` lies at it or beyond it.
std::vector<std::uint8_t> axis_hits(const std::vector<std::uint8_t>& mask, int n) {
  std::vector<std::uint8_t> hits(mask.size(), 0);
  const size_t strides[3] = {static_cast<size_t>(n) * n, static_cast<size_t>(n), 1};
  for (int axis = 0; axis < 3; ++axis) {
    const size_t stride = strides[axis];
    for (size_t start = 0; start < mask.size(); ++start) {
      if (start / stride % n != 0) continue;  // each line along the axis once, from its first voxel
      bool seen_before = false, seen_after = false;
      for (int k = 0; k < n; ++k) {
        const size_t forward = start + k * stride, backward = start + (n - 1 - k) * stride;
        seen_before = seen_before || mask[forward];
        seen_after = seen_after || mask[backward];
        hits[forward] += seen_before;
        hits[backward] += seen_after;
      }
    }
  }
  return hits;
}

}  // namespace

std::vector<std::uint8_t> solid_occupancy(const VoxelGrid& grid) {
  const int n = grid.resolution;
  const size_t cells = n > 0 ? static_cast<size_t>(n) * n * n : 0;
  if (n < 0 || grid.values.size() != cells * VoxelGrid::kChannels) {
    throw GeometryError("solid_occupancy: the grid has " + std::to_string(grid.values.size()) +
                        " values, not resolution^3 * " + std::to_string(VoxelGrid::kChannels) + " for resolution " +
                        std::to_string(n));
  }
  std::vector<std::uint8_t> surface(cells);
  for (size_t cell = 0; cell < cells; ++cell) surface[cell] = grid.values[cell * VoxelGrid::kChannels] > 0.5f;
  // The shell thickened by a voxel first, so that no axis ray slips through a diagonal gap of a
  // one-voxel-thin surface; the vote then fills what it encloses, and the erosion takes the
  // thickening back off the outside.
  const std::vector<std::uint8_t> hits = axis_hits(grown(surface, n, false), n);
  std::vector<std::uint8_t> outside(cells);
  for (size_t cell = 0; cell < cells; ++cell) outside[cell] = hits[cell] < kSolidMinHits;
  std::vector<std::uint8_t> solid = grown(outside, n, true);
  for (size_t cell = 0; cell < cells; ++cell) solid[cell] = !solid[cell] || surface[cell];
  return solid;
}

}  // namespace auvnet::geometry
