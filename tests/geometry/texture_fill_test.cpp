#include "auvnet/geometry/texture_fill.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace auvnet::geometry {
namespace {

// A horizontal ramp with a wide hole in the middle: filling keeps the known texels, gives every
// hole texel a colour within the ramp's range, and the reduced fill stays close to the full one.
TEST(TextureFill, FillsAHoleFromItsBorderAndKeepsTheRest) {
  cv::Mat ramp(64, 64, CV_8UC4);
  for (int r = 0; r < 64; ++r) {
    for (int c = 0; c < 64; ++c) ramp.at<cv::Vec4b>(r, c) = cv::Vec4b(static_cast<uchar>(4 * c), 100, 50, 255);
  }
  cv::Mat hole(64, 64, CV_8UC1, cv::Scalar(0));
  cv::rectangle(hole, cv::Rect(16, 16, 32, 32), cv::Scalar(255), cv::FILLED);
  cv::Mat holed = ramp.clone();
  holed.setTo(cv::Scalar::all(0), hole);

  cv::Mat full = holed.clone(), reduced = holed.clone();
  inpaint_rgba(full, hole, 2.0, 1);
  inpaint_rgba(reduced, hole, 2.0, 4);
  for (const cv::Mat* filled : {&full, &reduced}) {
    cv::Mat outside;
    cv::absdiff(*filled, ramp, outside);
    outside.setTo(cv::Scalar::all(0), hole);
    EXPECT_EQ(cv::countNonZero(outside.reshape(1)), 0);  // known texels untouched
    for (int r = 16; r < 48; ++r) {
      for (int c = 16; c < 48; ++c) {
        const cv::Vec4b t = filled->at<cv::Vec4b>(r, c);
        EXPECT_GE(t[0], 40);  // within the colours next to the hole, give or take a 4 x 4 block
        EXPECT_LE(t[0], 216);
        EXPECT_EQ(t[3], 255);
      }
    }
  }
  // Neither reproduces the ramp inside the hole exactly; the reduced fill must not be much worse.
  const auto error_in_hole = [&](const cv::Mat& filled) {
    cv::Mat difference;
    cv::absdiff(filled, ramp, difference);
    return cv::mean(difference, hole)[0];
  };
  std::printf("mean error in the hole: full %.1f, reduced %.1f\n", error_in_hole(full), error_in_hole(reduced));
  EXPECT_LT(error_in_hole(reduced), 1.5 * error_in_hole(full) + 2.0);
}

TEST(TextureFill, GutterGrowsOneRingPerStep) {
  cv::Mat rgba(9, 9, CV_8UC4, cv::Scalar::all(0));
  cv::Mat filled(9, 9, CV_8UC1, cv::Scalar(0));
  rgba.at<cv::Vec4b>(4, 4) = cv::Vec4b(200, 100, 50, 255);
  filled.at<uchar>(4, 4) = 255;
  const cv::Mat grown = grow_gutter(rgba, filled, cv::Mat(), 2);
  EXPECT_EQ(cv::countNonZero(grown), 25);  // the 5 x 5 block around the centre
  EXPECT_EQ(rgba.at<cv::Vec4b>(2, 2), cv::Vec4b(200, 100, 50, 255));
  EXPECT_EQ(rgba.at<cv::Vec4b>(1, 1), cv::Vec4b(0, 0, 0, 0));
}

}  // namespace
}  // namespace auvnet::geometry
