#include "nearest.h"

#include <nanoflann.hpp>

#include "auvnet/eval/error.h"

namespace auvnet::eval {

namespace {

using RowPoints = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct Adaptor {
  const RowPoints& points;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(points.rows()); }
  double kdtree_get_pt(size_t index, size_t dim) const {
    return points(static_cast<Eigen::Index>(index), static_cast<Eigen::Index>(dim));
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>, Adaptor, 3,
                                                   std::uint32_t>;

}  // namespace

struct NearestPoints::Tree {
  RowPoints points;
  Adaptor adaptor{points};
  KdTree tree;
  explicit Tree(const Eigen::MatrixXd& p)
      : points(p), tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

NearestPoints::NearestPoints(const Eigen::MatrixXd& points) {
  if (points.cols() != 3 || points.rows() == 0) throw EvalError("nearest-point search needs a non-empty #P by 3 set");
  tree_ = std::make_unique<Tree>(points);
}

NearestPoints::~NearestPoints() = default;

Eigen::Index NearestPoints::nearest(const Eigen::Vector3d& query, double* squared_distance) const {
  std::uint32_t index = 0;
  double distance = 0;
  tree_->tree.knnSearch(query.data(), 1, &index, &distance);
  if (squared_distance) *squared_distance = distance;
  return static_cast<Eigen::Index>(index);
}

}  // namespace auvnet::eval
