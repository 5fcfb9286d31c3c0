#include "auvnet/eval/view_metrics.h"

#include <cmath>
#include <opencv2/quality/qualityssim.hpp>
#include <string>

#include "auvnet/eval/error.h"
#include "nearest.h"

namespace auvnet::eval {

namespace {

void check_same_size(const cv::Mat& a, const cv::Mat& b, const char* what) {
  if (a.empty() || b.empty()) throw EvalError(std::string(what) + ": an image is empty");
  if (a.size() != b.size()) {
    throw EvalError(std::string(what) + ": images differ in size (" + std::to_string(a.cols) + "x" +
                    std::to_string(a.rows) + " and " + std::to_string(b.cols) + "x" + std::to_string(b.rows) + ")");
  }
}

cv::Mat silhouette(const cv::Mat& bgra) {
  if (bgra.type() != CV_8UC4) throw EvalError("silhouette_iou: an image is not 8-bit BGRA (CV_8UC4)");
  cv::Mat alpha;
  cv::extractChannel(bgra, alpha, 3);
  return alpha > 0;
}

double mean_distance_to(const Eigen::MatrixXd& from, const NearestPoints& to) {
  double sum = 0;
  for (Eigen::Index i = 0; i < from.rows(); ++i) {
    double squared = 0;
    to.nearest(from.row(i).transpose(), &squared);
    sum += std::sqrt(squared);
  }
  return sum / static_cast<double>(from.rows());
}

void check_points(const Eigen::MatrixXd& P, const char* name) {
  if (P.rows() == 0 || P.cols() != 3) {
    throw EvalError(std::string("chamfer_distance: ") + name + " is " + std::to_string(P.rows()) + " by " +
                    std::to_string(P.cols()) + ", not a non-empty #P by 3 point set");
  }
  if (!P.allFinite()) throw EvalError(std::string("chamfer_distance: ") + name + " holds NaN or infinite coordinates");
}

cv::Mat laid_over_white(const cv::Mat& bgra, const char* what) {
  if (bgra.type() == CV_8UC3) return bgra.clone();
  if (bgra.type() != CV_8UC4) {
    throw EvalError(std::string(what) + ": an image is neither 8-bit BGRA (CV_8UC4) nor BGR (CV_8UC3)");
  }
  cv::Mat bgr(bgra.size(), CV_8UC3);
  for (int r = 0; r < bgra.rows; ++r) {
    const cv::Vec4b* in = bgra.ptr<cv::Vec4b>(r);
    cv::Vec3b* out = bgr.ptr<cv::Vec3b>(r);
    for (int c = 0; c < bgra.cols; ++c) {
      const int a = in[c][3];
      // In integers, so the rounding is exact: 255 is odd, so no value lies halfway.
      for (int k = 0; k < 3; ++k) out[c][k] = static_cast<uchar>((in[c][k] * a + 255 * (255 - a) + 127) / 255);
    }
  }
  return bgr;
}

}  // namespace

cv::Mat over_white(const cv::Mat& bgra) { return laid_over_white(bgra, "over_white"); }

double ssim(const cv::Mat& a, const cv::Mat& b) {
  check_same_size(a, b, "ssim");
  const cv::Scalar per_channel =
      cv::quality::QualitySSIM::compute(laid_over_white(a, "ssim"), laid_over_white(b, "ssim"), cv::noArray());
  return (per_channel[0] + per_channel[1] + per_channel[2]) / 3.0;
}

double silhouette_iou(const cv::Mat& a, const cv::Mat& b) {
  check_same_size(a, b, "silhouette_iou");
  const cv::Mat sa = silhouette(a), sb = silhouette(b);
  const int united = cv::countNonZero(sa | sb);
  // Two empty silhouettes agree perfectly: a view that misses the shape in both is no error.
  return united == 0 ? 1.0 : static_cast<double>(cv::countNonZero(sa & sb)) / united;
}

double chamfer_distance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  check_points(A, "A");
  check_points(B, "B");
  return (mean_distance_to(A, NearestPoints(B)) + mean_distance_to(B, NearestPoints(A))) / 2.0;
}

}  // namespace auvnet::eval
