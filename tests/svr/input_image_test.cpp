// Images of any kind become the network's square RGB input over white, or a clear error.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "auvnet/svr/error.h"
#include "auvnet/svr/input_image.h"

namespace svr = auvnet::svr;

TEST(SvrInputImage, TransparentPixelsBecomeWhiteAndOpaqueOnesKeepTheirColour) {
  cv::Mat image(8, 8, CV_8UC4, cv::Scalar(0, 0, 0, 0));                     // transparent black
  image(cv::Rect(0, 0, 4, 8)).setTo(cv::Scalar(255, 0, 0, 255));            // opaque blue (BGR) left half
  const torch::Tensor t = svr::input_image(image, 8, "test");
  ASSERT_EQ(t.sizes(), (std::vector<int64_t>{3, 8, 8}));
  EXPECT_FLOAT_EQ(t[0][3][1].item<float>(), 0.0f);  // R of the blue
  EXPECT_FLOAT_EQ(t[2][3][1].item<float>(), 1.0f);  // B
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(t[c][3][6].item<float>(), 1.0f);  // white
}

TEST(SvrInputImage, HalfTransparentPixelsAreBlendedWithWhite) {
  cv::Mat image(4, 4, CV_8UC4, cv::Scalar(0, 0, 0, 51));  // black at alpha 0.2
  const torch::Tensor t = svr::input_image(image, 4, "test");
  EXPECT_NEAR(t[1][2][2].item<float>(), 0.8f, 1e-5);
}

TEST(SvrInputImage, GreyAndSixteenBitImagesAreConverted) {
  const cv::Mat grey(6, 6, CV_8UC1, cv::Scalar(128));
  const torch::Tensor g = svr::input_image(grey, 6, "test");
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(g[c][1][1].item<float>(), 128.0f / 255.0f, 1e-6);
  const cv::Mat deep(6, 6, CV_16UC3, cv::Scalar(65535, 0, 0));
  EXPECT_FLOAT_EQ(svr::input_image(deep, 6, "test")[2][0][0].item<float>(), 1.0f);
}

TEST(SvrInputImage, AWideImageIsPaddedWithWhiteToASquareAroundItsMiddle) {
  const cv::Mat wide(10, 30, CV_8UC3, cv::Scalar(0, 0, 0));
  const torch::Tensor t = svr::input_image(wide, 30, "test");
  EXPECT_FLOAT_EQ(t[0][15][15].item<float>(), 0.0f);  // the image
  EXPECT_FLOAT_EQ(t[0][2][15].item<float>(), 1.0f);   // the padding above
  EXPECT_FLOAT_EQ(t[0][27][15].item<float>(), 1.0f);  // and below
}

TEST(SvrInputImage, ResizesToTheAskedSize) {
  const cv::Mat big(300, 300, CV_8UC3, cv::Scalar(10, 20, 30));
  const torch::Tensor t = svr::input_image(big, 32, "test");
  EXPECT_EQ(t.sizes(), (std::vector<int64_t>{3, 32, 32}));
  EXPECT_NEAR(t[0][16][16].item<float>(), 30.0f / 255.0f, 1e-5);
}

TEST(SvrInputImage, EmptyFloatAndManyChannelImagesAreRefusedNamingThem) {
  EXPECT_THROW(svr::input_image(cv::Mat(), 8, "a.png"), svr::SvrError);
  EXPECT_THROW(svr::input_image(cv::Mat(4, 4, CV_32FC3), 8, "a.png"), svr::SvrError);
  try {
    svr::input_image(cv::Mat(4, 4, CV_8UC(5)), 8, "five.png");
    FAIL() << "no error";
  } catch (const svr::SvrError& e) {
    EXPECT_NE(std::string(e.what()).find("five.png"), std::string::npos);
  }
}

TEST(SvrInputImage, FilesThatAreMissingOrNoImagesAreRefusedNamingThem) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "svr_input_image_test";
  std::filesystem::create_directories(dir);
  EXPECT_THROW(svr::read_input_image(dir / "missing.png", 8), svr::SvrError);
  const std::filesystem::path text = dir / "text.png";
  std::FILE* f = std::fopen(text.c_str(), "w");
  std::fputs("not an image", f);
  std::fclose(f);
  try {
    svr::read_input_image(text, 8);
    FAIL() << "no error";
  } catch (const svr::SvrError& e) {
    EXPECT_NE(std::string(e.what()).find("text.png: not an image"), std::string::npos) << e.what();
  }
  const std::filesystem::path good = dir / "good.png";
  cv::imwrite(good.string(), cv::Mat(5, 7, CV_8UC3, cv::Scalar(0, 255, 0)));
  EXPECT_EQ(svr::read_input_image(good, 16).sizes(), (std::vector<int64_t>{3, 16, 16}));
}
