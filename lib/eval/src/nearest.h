#pragma once
// Nearest-point queries in 2, 3 or 5 dimensions (a nanoflann k-d tree), private to the evaluation layer.
#include <Eigen/Core>
#include <memory>

namespace auvnet::eval {

template <int Dim>
class NearestPointsIn {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;
  explicit NearestPointsIn(const Eigen::MatrixXd& points);  // #P by Dim, copied
  NearestPointsIn(NearestPointsIn&&) noexcept;
  NearestPointsIn& operator=(NearestPointsIn&&) noexcept;
  ~NearestPointsIn();
  // The index of the point nearest `query` and its squared distance.
  Eigen::Index nearest(const Point& query, double* squared_distance = nullptr) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

using NearestPoints = NearestPointsIn<3>;
using NearestPoints2d = NearestPointsIn<2>;
extern template class NearestPointsIn<2>;
extern template class NearestPointsIn<3>;
extern template class NearestPointsIn<5>;

}  // namespace auvnet::eval
