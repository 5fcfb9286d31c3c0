#include "auvnet/eval/view_metrics.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "auvnet/eval/error.h"

namespace auvnet::eval {
namespace {

// A 64 x 64 BGRA view: a blue disc of radius `radius` at (cx, 32) on transparent black.
cv::Mat disc_view(int cx, int radius) {
  cv::Mat view(64, 64, CV_8UC4, cv::Scalar::all(0));
  cv::circle(view, cv::Point(cx, 32), radius, cv::Scalar(200, 40, 10, 255), cv::FILLED);
  return view;
}

TEST(OverWhite, BlendsByAlphaAndRoundsToNearest) {
  cv::Mat bgra(1, 3, CV_8UC4);
  bgra.at<cv::Vec4b>(0, 0) = {10, 20, 30, 255};  // opaque: its colour
  bgra.at<cv::Vec4b>(0, 1) = {0, 0, 0, 0};       // transparent: white
  bgra.at<cv::Vec4b>(0, 2) = {0, 100, 255, 51};  // a = 0.2: 0.2 c + 204
  const cv::Mat bgr = over_white(bgra);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 30));
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 1), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 2), cv::Vec3b(204, 224, 255));
  EXPECT_THROW(over_white(cv::Mat(2, 2, CV_32FC4)), EvalError);
}

TEST(Ssim, IsOneForIdenticalImagesAndFallsWithDifference) {
  const cv::Mat a = disc_view(32, 12);
  EXPECT_NEAR(ssim(a, a), 1.0, 1e-9);
  const double near = ssim(a, disc_view(34, 12)), far = ssim(a, disc_view(44, 12));
  EXPECT_LT(near, 1.0);
  EXPECT_LT(far, near);
  // BGRA and its BGR over white are the same image to SSIM.
  EXPECT_NEAR(ssim(a, over_white(a)), 1.0, 1e-9);
  EXPECT_THROW(ssim(a, cv::Mat(32, 32, CV_8UC4, cv::Scalar::all(0))), EvalError);
  EXPECT_THROW(ssim(a, cv::Mat()), EvalError);
}

TEST(SilhouetteIou, MatchesPixelCounts) {
  cv::Mat a(4, 4, CV_8UC4, cv::Scalar::all(0)), b = a.clone();
  a(cv::Rect(0, 0, 2, 4)).setTo(cv::Scalar(0, 0, 0, 255));  // 8 pixels: columns 0, 1
  b(cv::Rect(1, 0, 2, 4)).setTo(cv::Scalar(0, 0, 0, 1));    // 8 pixels: columns 1, 2
  EXPECT_DOUBLE_EQ(silhouette_iou(a, b), 4.0 / 12.0);
  EXPECT_DOUBLE_EQ(silhouette_iou(a, a), 1.0);
  const cv::Mat empty(4, 4, CV_8UC4, cv::Scalar::all(0));
  EXPECT_DOUBLE_EQ(silhouette_iou(empty, empty), 1.0);
  EXPECT_DOUBLE_EQ(silhouette_iou(a, empty), 0.0);
  EXPECT_THROW(silhouette_iou(over_white(a), a), EvalError);
}

TEST(ChamferDistance, AsComputedByHand) {
  Eigen::MatrixXd A(2, 3), B(1, 3);
  A << 0, 0, 0, 2, 0, 0;
  B << 0, 1, 0;
  // A -> B: 1 and sqrt(5); B -> A: 1. (mean(1, sqrt 5) + 1) / 2.
  EXPECT_NEAR(chamfer_distance(A, B), ((1.0 + std::sqrt(5.0)) / 2.0 + 1.0) / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(chamfer_distance(A, A), 0.0);
  EXPECT_DOUBLE_EQ(chamfer_distance(A, B), chamfer_distance(B, A));
  EXPECT_THROW(chamfer_distance(A, Eigen::MatrixXd(0, 3)), EvalError);
  EXPECT_THROW(chamfer_distance(A, Eigen::MatrixXd::Zero(2, 2)), EvalError);
  Eigen::MatrixXd nan = B;
  nan(0, 1) = std::nan("");
  EXPECT_THROW(chamfer_distance(A, nan), EvalError);
}

}  // namespace
}  // namespace auvnet::eval
