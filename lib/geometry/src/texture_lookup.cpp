#include "auvnet/geometry/texture_lookup.h"

#include <cmath>

namespace auvnet::geometry {

namespace {

int wrap(int i, int n) {
  const int r = i % n;
  return r < 0 ? r + n : r;
}

}  // namespace

Eigen::Vector4f lookup_bilinear(const cv::Mat& rgba, double u, double v) {
  const int width = rgba.cols;
  const int height = rgba.rows;
  // Continuous texel coordinates with texel centres at integers.
  const double x = u * width - 0.5;
  const double y = (1.0 - v) * height - 0.5;
  const double x0 = std::floor(x);
  const double y0 = std::floor(y);
  const float fx = static_cast<float>(x - x0);
  const float fy = static_cast<float>(y - y0);
  // Wrap in double before narrowing, so huge coordinates cannot overflow an int.
  const int i0 = static_cast<int>(std::fmod(x0, width));
  const int j0 = static_cast<int>(std::fmod(y0, height));
  const int i[2] = {wrap(i0, width), wrap(i0 + 1, width)};
  const int j[2] = {wrap(j0, height), wrap(j0 + 1, height)};
  auto texel = [&](int jj, int ii) {
    const cv::Vec4b& t = rgba.at<cv::Vec4b>(j[jj], i[ii]);
    return Eigen::Vector4f(t[0], t[1], t[2], t[3]);
  };
  // a + f (b - a) rather than (1 - f) a + f b: equal texels give exactly their value, so a flat
  // region of a texture reads back without rounding.
  auto lerp = [](const Eigen::Vector4f& a, const Eigen::Vector4f& b, float f) -> Eigen::Vector4f { return a + f * (b - a); };
  const Eigen::Vector4f top = lerp(texel(0, 0), texel(0, 1), fx);
  const Eigen::Vector4f bottom = lerp(texel(1, 0), texel(1, 1), fx);
  return lerp(top, bottom, fy) / 255.0f;
}

}  // namespace auvnet::geometry
