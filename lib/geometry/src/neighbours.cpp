#include "auvnet/geometry/neighbours.h"

#include <nanoflann.hpp>
#include <utility>
#include <vector>

#include "auvnet/common/random.h"

namespace auvnet::geometry {

namespace {

// Lets nanoflann index the caller's row-major point matrix in place.
struct PointMatrixAdaptor {
  const PointMatrix& points;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(points.rows()); }
  float kdtree_get_pt(size_t index, size_t dim) const {
    return points(static_cast<Eigen::Index>(index), static_cast<Eigen::Index>(dim));
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<float, PointMatrixAdaptor>, PointMatrixAdaptor, 3, std::uint32_t>;

}  // namespace

NeighbourLists find_neighbours(const PointMatrix& points, float radius, int max_per_point,
                               std::uint64_t seed) {
  const PointMatrixAdaptor adaptor{points};
  const KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  const Eigen::Index n = points.rows();
  NeighbourLists lists;
  lists.indices = IndexMatrix::Constant(n, max_per_point, -1);
  lists.counts.resize(n);

  nanoflann::SearchParams params;
  params.sorted = false;
  std::vector<std::pair<std::uint32_t, float>> matches;
  std::vector<std::int32_t> others;
  Random random(seed);
  for (Eigen::Index i = 0; i < n; ++i) {
    matches.clear();
    // nanoflann's squared-L2 metric takes the squared radius and keeps distances strictly below it.
    tree.radiusSearch(points.row(i).data(), radius * radius, matches, params);
    // The order of the matches depends only on the points (the tree is built deterministically),
    // so the random choice below depends only on the points and the seed.
    others.clear();
    for (const auto& match : matches) {
      if (static_cast<Eigen::Index>(match.first) != i) others.push_back(static_cast<std::int32_t>(match.first));
    }
    lists.counts[i] = static_cast<int>(others.size());
    const size_t keep = std::min(others.size(), static_cast<size_t>(max_per_point));
    for (size_t k = 0; k < keep; ++k) {  // partial Fisher-Yates: a uniform subset of size keep
      const size_t pick = k + static_cast<size_t>(random.below(others.size() - k));
      std::swap(others[k], others[pick]);
      lists.indices(i, static_cast<Eigen::Index>(k)) = others[k];
    }
  }
  return lists;
}

}  // namespace auvnet::geometry
