#include "nearest.h"

#include <nanoflann.hpp>
#include <string>

#include "auvnet/eval/error.h"

namespace auvnet::eval {

namespace {

template <int Dim>
using RowPoints = Eigen::Matrix<double, Eigen::Dynamic, Dim, Eigen::RowMajor>;

template <int Dim>
struct Adaptor {
  const RowPoints<Dim>& points;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(points.rows()); }
  double kdtree_get_pt(size_t index, size_t dim) const {
    return points(static_cast<Eigen::Index>(index), static_cast<Eigen::Index>(dim));
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

template <int Dim>
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor<Dim>>, Adaptor<Dim>, Dim,
                                                   std::uint32_t>;

}  // namespace

template <int Dim>
struct NearestPointsIn<Dim>::Tree {
  RowPoints<Dim> points;
  Adaptor<Dim> adaptor{points};
  KdTree<Dim> tree;
  explicit Tree(const Eigen::MatrixXd& p)
      : points(p), tree(Dim, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

template <int Dim>
NearestPointsIn<Dim>::NearestPointsIn(const Eigen::MatrixXd& points) {
  if (points.cols() != Dim || points.rows() == 0) {
    throw EvalError("nearest-point search needs a non-empty #P by " + std::to_string(Dim) + " set");
  }
  tree_ = std::make_unique<Tree>(points);
}

template <int Dim>
NearestPointsIn<Dim>::NearestPointsIn(NearestPointsIn&&) noexcept = default;
template <int Dim>
NearestPointsIn<Dim>& NearestPointsIn<Dim>::operator=(NearestPointsIn&&) noexcept = default;
template <int Dim>
NearestPointsIn<Dim>::~NearestPointsIn() = default;

template <int Dim>
Eigen::Index NearestPointsIn<Dim>::nearest(const Point& query, double* squared_distance) const {
  std::uint32_t index = 0;
  double distance = 0;
  tree_->tree.knnSearch(query.data(), 1, &index, &distance);
  if (squared_distance) *squared_distance = distance;
  return static_cast<Eigen::Index>(index);
}

template class NearestPointsIn<2>;
template class NearestPointsIn<3>;
template class NearestPointsIn<5>;

}  // namespace auvnet::eval
