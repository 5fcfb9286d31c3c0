#pragma once
// Bilinear texture lookup with wrap-around, in the OBJ texture convention.
#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace auvnet::geometry {

// RGBA in [0, 1] of a CV_8UC4 RGBA image at texture coordinate (u, v), v = 0 at the bottom row.
// Texel centres sit at ((i + 0.5) / width, 1 - (j + 0.5) / height); coordinates outside [0, 1)
// wrap (repeat), as renderers do by default.
Eigen::Vector4f lookup_bilinear(const cv::Mat& rgba, double u, double v);

}  // namespace auvnet::geometry
