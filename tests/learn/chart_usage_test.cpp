#include "auvnet/learn/chart_usage.h"

#include <gtest/gtest.h>

#include "synthetic_shapes.h"

namespace learn = auvnet::learn;

TEST(ChartUsage, SharesOfThePriorAndTheMasker) {
  torch::manual_seed(0);
  learn::AuvNet net(auvnet::test::tiny_model(16));
  const std::vector<learn::TrainingShape> shapes = {auvnet::test::ellipsoid("a", 2000, {0.4f, 0.2f, 0.3f}, 16, 1)};
  // Make the masker put every point in chart 1: a large negative last bias.
  {
    torch::NoGradGuard no_grad;
    net->masker->mlp->out->bias.fill_(-50.0f);
  }
  const learn::ChartUsage usage = learn::chart_usage(net, shapes, 500);
  ASSERT_EQ(usage.learned.size(), 2u);
  EXPECT_DOUBLE_EQ(usage.learned[0], 0.0);
  EXPECT_DOUBLE_EQ(usage.learned[1], 1.0);
  ASSERT_EQ(usage.prior.size(), 2u);  // the ellipsoid's prior: front if n_y > -0.5, most of it
  EXPECT_GT(usage.prior[0], 0.6);
  EXPECT_NEAR(usage.prior[0] + usage.prior[1], 1.0, 1e-12);
  const std::vector<std::string> warnings = learn::chart_usage_warnings(usage);
  ASSERT_EQ(warnings.size(), 2u);  // chart 0 empty, chart 1 everything
  EXPECT_NE(warnings[0].find("chart 0 holds 0.0 %"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("chart 1 holds 100.0 %"), std::string::npos) << warnings[1];
}

TEST(ChartUsage, WarnsOnlyForAChartThePriorGaveRoom) {
  // A small chart is fine where the prior made it small too (a car's underside).
  EXPECT_TRUE(learn::chart_usage_warnings({{0.5, 0.47, 0.03}, {0.5, 0.46, 0.04}}).empty());
  EXPECT_EQ(learn::chart_usage_warnings({{0.5, 0.47, 0.03}, {0.5, 0.4, 0.1}}).size(), 1u);
  EXPECT_EQ(learn::chart_usage_warnings({{0.97, 0.03}, {}}).size(), 2u);  // no prior: both ends reported
  EXPECT_EQ(learn::format_shares({0.5, 0.25, 0.25}), "50.0 % 25.0 % 25.0 %");
}
