#include "auvnet/eval/label_images.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "auvnet/eval/error.h"
#include "auvnet/geometry/uv_raster.h"

namespace auvnet::eval {

int LabelImages::at(int chart, const Eigen::Vector2d& tex) const {
  if (chart < 0 || chart >= static_cast<int>(images.size()) || images[static_cast<size_t>(chart)].empty()) return -1;
  const cv::Mat& image = images[static_cast<size_t>(chart)];
  const int size = image.rows;
  const int col = std::clamp(static_cast<int>(tex.x() * size), 0, size - 1);
  const int row = std::clamp(static_cast<int>((1.0 - tex.y()) * size), 0, size - 1);
  return image.at<int>(row, col);
}

namespace {

// Every texel below zero takes the label of the nearest labelled texel (OpenCV's labelled distance
// transform: each labelled texel is a seed, its label found through the seed's connected label).
void fill_from_nearest(cv::Mat& labels) {
  const cv::Mat unlabelled = labels < 0;  // 255 where empty; distanceTransform measures to zeros
  if (cv::countNonZero(unlabelled) == static_cast<int>(labels.total())) return;
  cv::Mat distance, nearest;
  cv::distanceTransform(unlabelled, distance, nearest, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  // DIST_LABEL_PIXEL numbers the zero (labelled) texels 1, 2, ... in scan order.
  std::vector<int> seed_label(1, -1);
  for (int r = 0; r < labels.rows; ++r)
    for (int c = 0; c < labels.cols; ++c)
      if (labels.at<int>(r, c) >= 0) seed_label.push_back(labels.at<int>(r, c));
  for (int r = 0; r < labels.rows; ++r)
    for (int c = 0; c < labels.cols; ++c)
      if (labels.at<int>(r, c) < 0) labels.at<int>(r, c) = seed_label[static_cast<size_t>(nearest.at<int>(r, c))];
}

}  // namespace

LabelImages rasterise_labels(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV,
                             const Eigen::MatrixXi& FUV, const Eigen::VectorXi& face_chart,
                             const Eigen::VectorXi& face_labels, int charts, int size) {
  if (FUV.rows() != F.rows() || face_chart.size() != F.rows() || face_labels.size() != F.rows()) {
    throw EvalError("rasterise_labels: faces, UV faces, charts and labels differ in count");
  }
  // The outer skin wins where faces overlap in UV space: the priority is the distance from the centre.
  Eigen::VectorXd priority(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    priority[f] = ((V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))) / 3.0).norm();
  }
  LabelImages result;
  for (int chart = 0; chart < charts; ++chart) {
    std::vector<int> faces;
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      if (face_chart[f] == chart && face_labels[f] >= 0) faces.push_back(static_cast<int>(f));
    cv::Mat labels(size, size, CV_32S, cv::Scalar(-1));
    const auto sources = geometry::rasterize_uv(UV, FUV, faces, size, priority);
    for (int i = 0; i < size * size; ++i) {
      if (sources[static_cast<size_t>(i)].face >= 0) labels.at<int>(i / size, i % size) = face_labels[sources[static_cast<size_t>(i)].face];
    }
    fill_from_nearest(labels);
    result.images.push_back(labels);
  }
  return result;
}

}  // namespace auvnet::eval
