#pragma once
// Nearest-point queries in 3D (a nanoflann k-d tree), private to the evaluation layer.
#include <Eigen/Core>
#include <memory>

namespace auvnet::eval {

class NearestPoints {
 public:
  explicit NearestPoints(const Eigen::MatrixXd& points);  // #P by 3, copied
  ~NearestPoints();
  // The index of the point nearest `query` and its squared distance.
  Eigen::Index nearest(const Eigen::Vector3d& query, double* squared_distance = nullptr) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace auvnet::eval
