#pragma once
// Filling the texels of a texture that no surface covers, so that filtering and other shapes'
// lookups read plausible colours instead of the background.
#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace auvnet::geometry {

// Telea inpainting (cv::inpaint) of the texels where `mask` (CV_8UC1) is non-zero, colour and
// alpha separately. With `reduction` > 1 Telea runs on the image reduced by that factor (each
// reduced texel the mean of its known texels) and the masked texels take its bilinear
// enlargement: for wide empty areas, where full resolution buys nothing and costs reduction^2.
//   rgba  CV_8UC4, changed in place
void inpaint_rgba(cv::Mat& rgba, const cv::Mat& mask, double radius, int reduction = 1);

// Grows the colours of `filled` texels (CV_8UC1 non-zero) outwards, one ring per step, each new
// texel the mean of its filled 8-neighbours; texels in `keep` (CV_8UC1 non-zero, may be empty)
// are never overwritten. A gutter around charts, far faster than cv::inpaint on thin bands.
//   rgba     CV_8UC4, changed in place
//   returns  the filled mask after growing
cv::Mat grow_gutter(cv::Mat& rgba, const cv::Mat& filled, const cv::Mat& keep, int steps);

// The RGBA texel of a colour in [0, 1] (clamped, rounded).
cv::Vec4b to_texel(const Eigen::Vector4f& rgba);

}  // namespace auvnet::geometry
