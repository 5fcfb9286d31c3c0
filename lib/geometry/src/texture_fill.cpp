#include "auvnet/geometry/texture_fill.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

namespace auvnet::geometry {

void inpaint_rgba(cv::Mat& rgba, const cv::Mat& mask, double radius) {
  if (cv::countNonZero(mask) == 0) return;
  cv::Mat rgb, alpha;
  cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
  cv::extractChannel(rgba, alpha, 3);
  cv::inpaint(rgb, mask, rgb, radius, cv::INPAINT_TELEA);
  cv::inpaint(alpha, mask, alpha, radius, cv::INPAINT_TELEA);
  cv::Mat channels[4];
  cv::split(rgb, channels);
  channels[3] = alpha;
  cv::merge(channels, 4, rgba);
}

cv::Mat grow_gutter(cv::Mat& rgba, const cv::Mat& filled_in, const cv::Mat& keep, int steps) {
  cv::Mat filled = filled_in.clone();
  for (int step = 0; step < steps; ++step) {
    cv::Mat next = filled.clone();
    for (int row = 0; row < rgba.rows; ++row) {
      for (int col = 0; col < rgba.cols; ++col) {
        if (filled.at<uchar>(row, col) || (!keep.empty() && keep.at<uchar>(row, col))) continue;
        cv::Vec4i sum(0, 0, 0, 0);
        int count = 0;
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const int r = row + dr, c = col + dc;
            if (r < 0 || c < 0 || r >= rgba.rows || c >= rgba.cols || !filled.at<uchar>(r, c)) continue;
            sum += cv::Vec4i(rgba.at<cv::Vec4b>(r, c));
            ++count;
          }
        }
        if (count == 0) continue;
        cv::Vec4b& texel = rgba.at<cv::Vec4b>(row, col);
        for (int k = 0; k < 4; ++k) texel[k] = static_cast<uchar>((sum[k] + count / 2) / count);
        next.at<uchar>(row, col) = 255;
      }
    }
    filled = next;
  }
  return filled;
}

cv::Vec4b to_texel(const Eigen::Vector4f& rgba) {
  cv::Vec4b texel;
  for (int c = 0; c < 4; ++c) texel[c] = cv::saturate_cast<uchar>(std::lround(std::clamp(rgba[c], 0.0f, 1.0f) * 255.0f));
  return texel;
}

}  // namespace auvnet::geometry
