// The SVR networks have the shapes they claim, for both presets' layouts and odd sizes.
#include <gtest/gtest.h>

#include "auvnet/svr/error.h"
#include "auvnet/svr/networks.h"

namespace svr = auvnet::svr;

namespace {

svr::SvrLayout small_layout() {
  svr::SvrLayout l;
  l.image_size = 48;
  l.encoder_widths = {4, 8, 8, 16};
  l.shape_code = 12;
  l.texture_code = 10;
  l.charts = 3;
  l.chart_size = 16;
  l.decoder_channels = 32;
  l.implicit_widths = {24, 16};
  return l;
}

}  // namespace

TEST(SvrNetworks, EncoderGivesBothCodesAndTheShapeCodeIsInTheRunsRange) {
  const svr::SvrLayout l = small_layout();
  svr::ImageEncoder encoder(l);
  auto [code, texture] = encoder->forward(torch::rand({5, 3, l.image_size, l.image_size}));
  EXPECT_EQ(code.sizes(), (std::vector<int64_t>{5, 12}));
  EXPECT_EQ(texture.sizes(), (std::vector<int64_t>{5, 10}));
  EXPECT_GT(code.min().item<float>(), 0.0f);  // a sigmoid, like the run's z
  EXPECT_LT(code.max().item<float>(), 1.0f);
}

TEST(SvrNetworks, EncoderIsResNet18WithTwoBlocksPerStage) {
  svr::ImageEncoder encoder(small_layout());
  int blocks = 0;
  for (const auto& child : encoder->body->children()) blocks += child->name().find("ResidualBlock") != std::string::npos;
  EXPECT_EQ(blocks, 8);
}

TEST(SvrNetworks, TextureDecoderGivesFourChannelsPerChartInZeroOne) {
  const svr::SvrLayout l = small_layout();
  svr::TextureDecoder decoder(l);
  const torch::Tensor images = decoder->forward(torch::randn({2, l.texture_code}));
  EXPECT_EQ(images.sizes(), (std::vector<int64_t>{2, 12, 16, 16}));
  EXPECT_GE(images.min().item<float>(), 0.0f);
  EXPECT_LE(images.max().item<float>(), 1.0f);
}

TEST(SvrNetworks, ImplicitDecoderGivesOneOccupancyPerPoint) {
  const svr::SvrLayout l = small_layout();
  svr::ImplicitDecoder decoder(l);
  const torch::Tensor occupancy = decoder->forward(torch::rand({3, l.shape_code}), torch::rand({3, 100, 3}) - 0.5);
  EXPECT_EQ(occupancy.sizes(), (std::vector<int64_t>{3, 100}));
  // The leaky clamp: values past [0, 1] only by a hundredth of the way the layer goes past.
  EXPECT_GT(occupancy.min().item<float>(), -0.5f);
  EXPECT_LT(occupancy.max().item<float>(), 1.5f);
}

TEST(SvrNetworks, PresetsBuildAndThePaperOneHasResNet18Widths) {
  EXPECT_EQ(svr::svr_preset("paper").encoder_widths, (std::vector<int>{64, 128, 256, 512}));
  EXPECT_EQ(svr::svr_preset("paper").chart_size, 512);
  svr::ImageEncoder cpu(svr::svr_preset("cpu"));
  EXPECT_THROW(svr::svr_preset("huge"), svr::SvrError);
}

TEST(SvrNetworks, LayoutsThatCannotBeBuiltAreRefused) {
  svr::SvrLayout l = small_layout();
  l.chart_size = 24;  // not 4 * 2^k
  EXPECT_THROW(svr::check_layout(l), svr::SvrError);
  l = small_layout();
  l.encoder_widths = {8, 8};
  EXPECT_THROW(svr::check_layout(l), svr::SvrError);
  l = small_layout();
  l.implicit_widths.clear();
  EXPECT_THROW(svr::check_layout(l), svr::SvrError);
}
