#include "auvnet/eval/point_transfer.h"

#include <memory>
#include <string>
#include <vector>

#include "auvnet/eval/error.h"
#include "nearest.h"

namespace auvnet::eval {

namespace {

// Throws "FUNCTION: WHAT is ACTUAL, not EXPECTED" unless the sizes agree.
void check_size(const char* what, Eigen::Index actual, Eigen::Index expected) {
  if (actual != expected) {
    throw EvalError(std::string(what) + " is " + std::to_string(actual) + ", not " + std::to_string(expected));
  }
}

// A tree over the given rows of `points`; null for no rows.
template <int Dim>
std::unique_ptr<NearestPointsIn<Dim>> tree_of(const Eigen::MatrixXd& points, const std::vector<Eigen::Index>& rows) {
  if (rows.empty()) return nullptr;
  Eigen::MatrixXd picked(static_cast<Eigen::Index>(rows.size()), points.cols());
  for (size_t r = 0; r < rows.size(); ++r) picked.row(static_cast<Eigen::Index>(r)) = points.row(rows[r]);
  return std::make_unique<NearestPointsIn<Dim>>(picked);
}

std::vector<Eigen::Index> labelled(const Eigen::VectorXi& labels) {
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < labels.size(); ++i)
    if (labels[i] >= 0) rows.push_back(i);
  return rows;
}

}  // namespace

Eigen::MatrixXd unit_box(const Eigen::MatrixXd& points) {
  check_size("unit_box: the column count of points", points.cols(), 3);
  if (points.rows() == 0) return points;
  const Eigen::RowVectorXd lo = points.colwise().minCoeff(), extent = points.colwise().maxCoeff() - lo;
  Eigen::MatrixXd boxed(points.rows(), 3);
  for (Eigen::Index d = 0; d < 3; ++d) {
    if (extent[d] > 0) {
      boxed.col(d) = (points.col(d).array() - lo[d]) / extent[d];
    } else {
      boxed.col(d).setConstant(0.5);
    }
  }
  return boxed;
}

Eigen::VectorXi nearest_labels(const Eigen::MatrixXd& from_points, const Eigen::VectorXi& from_labels,
                               const Eigen::MatrixXd& to_points) {
  check_size("nearest_labels: the size of from_labels", from_labels.size(), from_points.rows());
  check_size("nearest_labels: the column count of from_points", from_points.cols(), 3);
  check_size("nearest_labels: the column count of to_points", to_points.cols(), 3);
  const std::vector<Eigen::Index> rows = labelled(from_labels);
  const auto tree = tree_of<3>(from_points, rows);
  Eigen::VectorXi labels = Eigen::VectorXi::Constant(to_points.rows(), -1);
  if (!tree) return labels;
  for (Eigen::Index i = 0; i < to_points.rows(); ++i)
    labels[i] = from_labels[rows[static_cast<size_t>(tree->nearest(to_points.row(i).transpose()))]];
  return labels;
}

namespace {

// chart_nearest_labels for Dim coordinate columns.
template <int Dim>
Eigen::VectorXi chart_nearest(const Eigen::VectorXi& from_chart, const Eigen::MatrixXd& from_coords,
                              const Eigen::VectorXi& from_labels, const Eigen::VectorXi& to_chart,
                              const Eigen::MatrixXd& to_coords) {
  const std::vector<Eigen::Index> all = labelled(from_labels);
  std::vector<std::vector<Eigen::Index>> per_chart;
  for (Eigen::Index i : all) {
    const size_t k = static_cast<size_t>(from_chart[i]);
    if (k >= per_chart.size()) per_chart.resize(k + 1);
    per_chart[k].push_back(i);
  }
  std::vector<std::unique_ptr<NearestPointsIn<Dim>>> trees;
  for (const auto& rows : per_chart) trees.push_back(tree_of<Dim>(from_coords, rows));
  const auto any_chart = tree_of<Dim>(from_coords, all);

  Eigen::VectorXi labels = Eigen::VectorXi::Constant(to_chart.size(), -1);
  if (!any_chart) return labels;
  for (Eigen::Index i = 0; i < to_chart.size(); ++i) {
    const size_t k = static_cast<size_t>(to_chart[i]);
    const Eigen::Matrix<double, Dim, 1> query = to_coords.row(i).transpose();
    const bool own = k < trees.size() && trees[k];
    const Eigen::Index hit = own ? per_chart[k][static_cast<size_t>(trees[k]->nearest(query))]
                                 : all[static_cast<size_t>(any_chart->nearest(query))];
    labels[i] = from_labels[hit];
  }
  return labels;
}

}  // namespace

Eigen::VectorXi chart_nearest_labels(const Eigen::VectorXi& from_chart, const Eigen::MatrixXd& from_coords,
                                     const Eigen::VectorXi& from_labels, const Eigen::VectorXi& to_chart,
                                     const Eigen::MatrixXd& to_coords) {
  check_size("chart_nearest_labels: the row count of from_coords", from_coords.rows(), from_chart.size());
  check_size("chart_nearest_labels: the size of from_labels", from_labels.size(), from_chart.size());
  check_size("chart_nearest_labels: the row count of to_coords", to_coords.rows(), to_chart.size());
  check_size("chart_nearest_labels: the column count of to_coords", to_coords.cols(), from_coords.cols());
  if ((from_chart.size() && from_chart.minCoeff() < 0) || (to_chart.size() && to_chart.minCoeff() < 0)) {
    throw EvalError("chart_nearest_labels: a negative chart index");
  }
  if (from_coords.cols() == 2) return chart_nearest<2>(from_chart, from_coords, from_labels, to_chart, to_coords);
  check_size("chart_nearest_labels: the column count of from_coords (2 or 5)", from_coords.cols(), 5);
  return chart_nearest<5>(from_chart, from_coords, from_labels, to_chart, to_coords);
}

Eigen::MatrixXd texture_and_box(const Eigen::MatrixXd& tex, const Eigen::MatrixXd& points) {
  check_size("texture_and_box: the column count of tex", tex.cols(), 2);
  check_size("texture_and_box: the row count of points", points.rows(), tex.rows());
  Eigen::MatrixXd joint(tex.rows(), 5);
  joint << tex, unit_box(points);
  return joint;
}

}  // namespace auvnet::eval
