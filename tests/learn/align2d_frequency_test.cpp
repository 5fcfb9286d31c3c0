#include "auvnet/learn/frequency_encoding.h"

#include <gtest/gtest.h>

#include <cmath>

#include "auvnet/learn/align2d/align_net.h"
#include "auvnet/learn/align2d/align_trainer.h"
#include "auvnet/learn/error.h"

namespace align2d = auvnet::learn::align2d;

TEST(Align2dFrequencies, OpenBandsAreSinesAndCosinesOfDoublingFrequency) {
  const torch::Tensor uv = torch::tensor({{0.25f, -0.5f}, {0.1f, 0.9f}});
  const torch::Tensor e = auvnet::learn::encode_frequencies(uv, 3, 3);
  ASSERT_EQ(e.size(1), auvnet::learn::encoded_size(3));
  EXPECT_TRUE(torch::equal(e.slice(1, 0, 2), uv));
  for (int k = 0; k < 3; ++k) {
    for (int row = 0; row < 2; ++row) {
      for (int axis = 0; axis < 2; ++axis) {
        const double angle = std::pow(2.0, k) * M_PI * uv[row][axis].item<double>();
        EXPECT_NEAR(e[row][2 + 4 * k + axis].item<double>(), std::sin(angle), 1e-5) << "band " << k;
        EXPECT_NEAR(e[row][4 + 4 * k + axis].item<double>(), std::cos(angle), 1e-5) << "band " << k;
      }
    }
  }
}

TEST(Align2dFrequencies, BandsOpenOneAfterTheOther) {
  const torch::Tensor uv = torch::tensor({{0.3f, 0.7f}});
  const torch::Tensor full = auvnet::learn::encode_frequencies(uv, 3, 3);
  const torch::Tensor closed = auvnet::learn::encode_frequencies(uv, 3, 0);
  EXPECT_TRUE(torch::equal(closed.slice(1, 0, 2), uv));
  EXPECT_TRUE(torch::equal(auvnet::learn::encode_frequencies(uv, 0, 0), uv));  // no bands: uv itself
  EXPECT_TRUE(torch::all(closed.slice(1, 2) == 0).item<bool>());
  // 1.5 bands: the first fully open, the second at the window's middle (weight 1/2), the third shut.
  const torch::Tensor half = auvnet::learn::encode_frequencies(uv, 3, 1.5);
  EXPECT_TRUE(torch::allclose(half.slice(1, 2, 6), full.slice(1, 2, 6)));
  EXPECT_TRUE(torch::allclose(half.slice(1, 6, 10), 0.5 * full.slice(1, 6, 10)));
  EXPECT_TRUE(torch::all(half.slice(1, 10) == 0).item<bool>());
}

TEST(Align2dFrequencies, TheScheduleOpensTheBandsAfterThePrior) {
  align2d::TrainOptions options;
  options.prior_epochs = 4;
  options.band_epochs = 10;
  EXPECT_EQ(options.band_progress(0, 6), 0);
  EXPECT_EQ(options.band_progress(4, 6), 0);
  EXPECT_DOUBLE_EQ(options.band_progress(9, 6), 3);
  EXPECT_EQ(options.band_progress(14, 6), 6);
  EXPECT_EQ(options.band_progress(100, 6), 6);
  options.band_epochs = 0;
  EXPECT_EQ(options.band_progress(0, 6), 6);
}

TEST(Align2dFrequencies, TheGeneratorReadsTheBands) {
  align2d::AlignNetOptions o;
  o.encoder = {16, {8, 16}, 16, 8};
  o.uv_mapper_width = 16;
  o.generator = {16, 4};
  o.octaves = 4;
  align2d::AlignNet net(o);
  const torch::Tensor uv = torch::rand({10, 2}) * 2 - 1;
  EXPECT_EQ(net->basis(uv).sizes(), (std::vector<int64_t>{10, 4}));
  // Shutting the bands changes the basis: the generator does read them.
  const torch::Tensor open = net->basis(uv);
  net->set_band_progress(0);
  EXPECT_FALSE(torch::allclose(net->basis(uv), open));
  o.octaves = 17;
  try {
    align2d::AlignNet{o};
    ADD_FAILURE() << "17 octaves accepted";
  } catch (const auvnet::learn::LearnError& e) {
    EXPECT_NE(std::string(e.what()).find("frequency bands 0 to 16"), std::string::npos) << e.what();
  }
}
