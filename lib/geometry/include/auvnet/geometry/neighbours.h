#pragma once
// Neighbour lists for the smoothness loss, so training never builds dense distance matrices.
#include <cstdint>

#include "auvnet/geometry/point_cloud.h"

namespace auvnet::geometry {

using IndexMatrix = Eigen::Matrix<std::int32_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct NeighbourLists {
  // #P by K: up to K other points within the radius, drawn at random among all of them
  // (seeded), padded with -1.
  IndexMatrix indices;
  // #P: how many other points lie within the radius in all. With `indices` this gives an
  // unbiased estimate of the loss's sum over all neighbours (count times the mean over the K).
  Eigen::VectorXi counts;
};

// Neighbours of every point within `radius` (strictly closer), found with a nanoflann k-d tree.
NeighbourLists find_neighbours(const PointMatrix& points, float radius, int max_per_point,
                               std::uint64_t seed);

}  // namespace auvnet::geometry
