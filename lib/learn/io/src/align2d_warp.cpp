#include "auvnet/learn/io/align2d_warp.h"

#include <opencv2/imgproc.hpp>
#include <string>

#include "auvnet/common/random.h"
#include "auvnet/learn/error.h"

namespace auvnet::learn::align2d {

cv::Point2d Warp::apply(const cv::Point2d& p) const {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1);
  return {q[0] / q[2], q[1] / q[2]};
}

Warp Warp::inverse() const { return {h.inv()}; }

Warp random_warp(int side, double jitter, std::uint64_t seed) {
  if (side < 2) throw LearnError("random warp: the canvas side must be at least 2, got " + std::to_string(side));
  // Below a quarter of the side every corner stays in its own quarter of the canvas, so the
  // corners keep their order and the quadrilateral stays convex: the map is invertible.
  if (!(jitter >= 0 && jitter < 0.25)) {
    throw LearnError("random warp: the corner jitter must be in [0, 0.25) of the side, got " + std::to_string(jitter));
  }
  Random random(seed);
  const auto s = static_cast<float>(side - 1);
  const cv::Point2f from[4] = {{0, 0}, {s, 0}, {s, s}, {0, s}};
  cv::Point2f to[4];
  const double reach = jitter * side;
  for (int k = 0; k < 4; ++k) {
    const double dx = (2 * random.uniform() - 1) * reach, dy = (2 * random.uniform() - 1) * reach;
    to[k] = {static_cast<float>(from[k].x + dx), static_cast<float>(from[k].y + dy)};
  }
  Warp warp;
  warp.h = cv::Matx33d(cv::getPerspectiveTransform(from, to));
  return warp;
}

}  // namespace auvnet::learn::align2d
