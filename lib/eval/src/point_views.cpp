#include "auvnet/eval/point_views.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "auvnet/eval/error.h"

namespace auvnet::eval {

namespace {

// The view's image axes (right, down) and its depth axis (towards the viewer).
struct Axes {
  Eigen::Vector3d right, down, towards;
};

Axes axes_of(View view) {
  switch (view) {
    case View::top: return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
    case View::side: return {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
    case View::front: return {-Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  }
  throw EvalError("point_view: an unknown view");
}

}  // namespace

cv::Mat point_view(const Eigen::MatrixXd& points, const std::vector<cv::Vec3b>& colours, View view, int width,
                   int height, int radius) {
  if (points.cols() != 3 || static_cast<size_t>(points.rows()) != colours.size()) {
    throw EvalError("point_view: " + std::to_string(colours.size()) + " colours for " + std::to_string(points.rows()) +
                    " points (#P by 3 needed)");
  }
  if (width <= 0 || height <= 0) throw EvalError("point_view: an image needs a positive size");
  cv::Mat image(height, width, CV_8UC3, cv::Scalar::all(255));
  if (points.rows() == 0) return image;
  const Axes a = axes_of(view);
  const Eigen::VectorXd x = points * a.right, y = points * a.down, depth = points * a.towards;
  const double margin = radius + 3;
  const double scale = std::min((width - 2 * margin) / std::max(x.maxCoeff() - x.minCoeff(), 1e-12),
                                (height - 2 * margin) / std::max(y.maxCoeff() - y.minCoeff(), 1e-12));
  const double x0 = 0.5 * (width - scale * (x.maxCoeff() + x.minCoeff())),
               y0 = 0.5 * (height - scale * (y.maxCoeff() + y.minCoeff()));
  const double near = depth.maxCoeff(), range = std::max(near - depth.minCoeff(), 1e-12);
  cv::Mat zbuffer(height, width, CV_64F, cv::Scalar(-std::numeric_limits<double>::infinity()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const int cx = static_cast<int>(std::lround(x0 + scale * x[i])), cy = static_cast<int>(std::lround(y0 + scale * y[i]));
    const double shade = 1.0 - 0.45 * (near - depth[i]) / range;
    const cv::Vec3b& c = colours[static_cast<size_t>(i)];
    const cv::Vec3b shaded(cv::saturate_cast<uchar>(c[0] * shade), cv::saturate_cast<uchar>(c[1] * shade),
                           cv::saturate_cast<uchar>(c[2] * shade));
    for (int r = std::max(0, cy - radius); r <= std::min(height - 1, cy + radius); ++r) {
      for (int q = std::max(0, cx - radius); q <= std::min(width - 1, cx + radius); ++q) {
        if (depth[i] <= zbuffer.at<double>(r, q)) continue;
        zbuffer.at<double>(r, q) = depth[i];
        image.at<cv::Vec3b>(r, q) = shaded;
      }
    }
  }
  return image;
}

cv::Vec3b part_colour(int label) {
  static const cv::Vec3b palette[] = {{160, 160, 160}, {220, 120, 40}, {40, 140, 240}, {80, 200, 80}, {200, 80, 200}};
  return label < 0 ? cv::Vec3b(215, 215, 215) : palette[label % 5];
}

std::vector<cv::Vec3b> correctness_colours(const Eigen::VectorXi& truth, const Eigen::VectorXi& predicted) {
  if (truth.size() != predicted.size()) {
    throw EvalError("correctness_colours: " + std::to_string(predicted.size()) + " predicted labels for " +
                    std::to_string(truth.size()) + " true ones");
  }
  std::vector<cv::Vec3b> colours(static_cast<size_t>(truth.size()));
  for (Eigen::Index i = 0; i < truth.size(); ++i) {
    colours[static_cast<size_t>(i)] = truth[i] < 0 ? cv::Vec3b(215, 215, 215)
                                      : predicted[i] == truth[i] ? cv::Vec3b(60, 170, 40)
                                                                 : cv::Vec3b(40, 40, 220);
  }
  return colours;
}

}  // namespace auvnet::eval
