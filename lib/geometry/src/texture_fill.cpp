#include "auvnet/geometry/texture_fill.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

namespace auvnet::geometry {

namespace {

// Telea at full resolution, colour and alpha separately (cv::inpaint takes 1 or 3 channels).
void inpaint_full(cv::Mat& rgba, const cv::Mat& mask, double radius) {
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

}  // namespace

void inpaint_rgba(cv::Mat& rgba, const cv::Mat& mask, double radius, int reduction) {
  if (cv::countNonZero(mask) == 0) return;
  if (reduction <= 1) return inpaint_full(rgba, mask, radius);
  // Each reduced texel is the mean of the known texels of its block (area averages of colour x
  // known and of known); blocks without any are what Telea fills.
  const cv::Size reduced((rgba.cols + reduction - 1) / reduction, (rgba.rows + reduction - 1) / reduction);
  cv::Mat known, colour, known4, weight, sum;
  cv::Mat(mask == 0).convertTo(known, CV_32F, 1.0 / 255.0);
  rgba.convertTo(colour, CV_32FC4);
  cv::merge(std::vector<cv::Mat>(4, known), known4);
  cv::resize(colour.mul(known4), sum, reduced, 0, 0, cv::INTER_AREA);
  cv::resize(known4, weight, reduced, 0, 0, cv::INTER_AREA);
  cv::Mat mean, small;
  cv::divide(sum, weight, mean);  // 0 where a block has no known texel
  mean.convertTo(small, CV_8UC4);
  cv::Mat weight1;
  cv::extractChannel(weight, weight1, 0);
  inpaint_full(small, weight1 == 0, radius);
  cv::Mat up;
  cv::resize(small, up, rgba.size(), 0, 0, cv::INTER_LINEAR);
  up.copyTo(rgba, mask);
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
