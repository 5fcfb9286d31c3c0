#include "auvnet/geometry/texture_lookup.h"

#include <gtest/gtest.h>

namespace geo = auvnet::geometry;

namespace {

// 2 x 2 RGBA image: top row (v near 1) red, green; bottom row blue, white.
cv::Mat four_texels() {
  cv::Mat image(2, 2, CV_8UC4);
  image.at<cv::Vec4b>(0, 0) = {255, 0, 0, 255};
  image.at<cv::Vec4b>(0, 1) = {0, 255, 0, 255};
  image.at<cv::Vec4b>(1, 0) = {0, 0, 255, 255};
  image.at<cv::Vec4b>(1, 1) = {255, 255, 255, 0};
  return image;
}

}  // namespace

TEST(TextureLookup, TexelCentresAreExact) {
  const cv::Mat image = four_texels();
  EXPECT_EQ(geo::lookup_bilinear(image, 0.25, 0.75), Eigen::Vector4f(1, 0, 0, 1));  // top left
  EXPECT_EQ(geo::lookup_bilinear(image, 0.75, 0.75), Eigen::Vector4f(0, 1, 0, 1));
  EXPECT_EQ(geo::lookup_bilinear(image, 0.25, 0.25), Eigen::Vector4f(0, 0, 1, 1));  // v = 0 is the bottom
  EXPECT_EQ(geo::lookup_bilinear(image, 0.75, 0.25), Eigen::Vector4f(1, 1, 1, 0));
}

TEST(TextureLookup, BlendsBetweenCentres) {
  const Eigen::Vector4f middle = geo::lookup_bilinear(four_texels(), 0.5, 0.75);
  EXPECT_TRUE(middle.isApprox(Eigen::Vector4f(0.5f, 0.5f, 0, 1)));
  const Eigen::Vector4f centre = geo::lookup_bilinear(four_texels(), 0.5, 0.5);
  EXPECT_TRUE(centre.isApprox(Eigen::Vector4f(0.5f, 0.5f, 0.5f, 0.75f)));
}

TEST(TextureLookup, WrapsAround) {
  const cv::Mat image = four_texels();
  EXPECT_EQ(geo::lookup_bilinear(image, 1.25, 0.75), geo::lookup_bilinear(image, 0.25, 0.75));
  EXPECT_EQ(geo::lookup_bilinear(image, -0.75, -0.25), geo::lookup_bilinear(image, 0.25, 0.75));
  // At u = 0 the left column blends with the right one across the wrap.
  EXPECT_TRUE(geo::lookup_bilinear(image, 0.0, 0.75).isApprox(Eigen::Vector4f(0.5f, 0.5f, 0, 1)));
}
