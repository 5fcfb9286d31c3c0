#pragma once
// The random perspective warps of the 2D alignment experiment (paper Sec. 3.1), kept per image so
// that the alignment can be measured exactly.
#include <cstdint>
#include <opencv2/core.hpp>

namespace auvnet::learn::align2d {

// A perspective map of the canvas in OpenCV's pixel coordinates (pixel (x, y) centred at (x, y)):
// p -> h p in homogeneous coordinates; cv::warpPerspective(canvas, out, h, ...) draws the warped image.
struct Warp {
  cv::Matx33d h = cv::Matx33d::eye();

  cv::Point2d apply(const cv::Point2d& p) const;
  Warp inverse() const;
};

// The warp that moves the canvas corners (0, 0), (S-1, 0), (S-1, S-1), (0, S-1) of a canvas of
// side S each by an independent uniform offset in [-jitter S, jitter S] in x and in y.
// The same seed gives the same warp. jitter in [0, 0.25) so the corners cannot cross over
// (the map stays invertible and keeps the orientation); throws LearnError otherwise.
Warp random_warp(int side, double jitter, std::uint64_t seed);

}  // namespace auvnet::learn::align2d
