#include <gtest/gtest.h>
#include <torch/torch.h>

#include "auvnet/learn/auv_net.h"
#include "auvnet/learn/error.h"
#include "synthetic_shapes.h"

namespace learn = auvnet::learn;

TEST(Model, OutputsHaveThePaperShapes) {
  torch::manual_seed(0);
  learn::AuvNet net(auvnet::test::tiny_model(16));
  const learn::ShapeCode code = net->encode(torch::rand({5, 16, 16, 16}));
  EXPECT_EQ(code.z.sizes(), (std::vector<int64_t>{8}));
  EXPECT_EQ(code.coefficients.size(0), (8 + 4) * 9);
  EXPECT_GE(code.z.min().item<float>(), 0.0f);  // sigmoid
  const learn::AuvNetOutput out = net->forward(code, torch::rand({100, 3}) - 0.5, torch::randn({100, 3}));
  EXPECT_EQ(out.uv.sizes(), (std::vector<int64_t>{100, 2}));
  EXPECT_EQ(out.masks.sizes(), (std::vector<int64_t>{100, 2}));
  ASSERT_EQ(out.channels.size(), 2u);
  EXPECT_EQ(out.channels[1].sizes(), (std::vector<int64_t>{100, 9}));
  EXPECT_TRUE(torch::allclose(out.masks.sum(1), torch::ones({100})));
}

TEST(Model, ChairMaskerGivesFourMasksSummingToOne) {
  torch::manual_seed(1);
  learn::ModelOptions options = auvnet::test::tiny_model(16);
  options.masker = learn::MaskerKind::chair;
  options.generators = {{16, 4}, {16, 4}, {16, 4}, {16, 4}};
  learn::AuvNet net(options);
  const learn::ShapeCode code = net->encode(torch::rand({5, 16, 16, 16}));
  const torch::Tensor normals = torch::nn::functional::normalize(torch::randn({500, 3}),
                                                                 torch::nn::functional::NormalizeFuncOptions().dim(1));
  const torch::Tensor masks = net->forward(code, torch::rand({500, 3}) - 0.5, normals).masks;
  ASSERT_EQ(masks.size(1), 4);
  EXPECT_TRUE(torch::allclose(masks.sum(1), torch::ones({500}), 1e-5, 1e-6));
  EXPECT_GE(masks.min().item<float>(), 0.0f);
  // a + c is the normal gate m_n, a + b the predicted mask m_p: their product is a.
  const torch::Tensor m_n = masks.select(1, 0) + masks.select(1, 2);
  const torch::Tensor m_p = masks.select(1, 0) + masks.select(1, 1);
  EXPECT_TRUE(torch::allclose(m_n * m_p, masks.select(1, 0), 1e-5, 1e-6));
}

TEST(Model, SoftmaxMaskerGivesOneMaskPerGenerator) {
  torch::manual_seed(3);
  learn::ModelOptions options = auvnet::test::tiny_model(16);
  options.masker = learn::MaskerKind::softmax;
  options.generators = {{16, 4}, {16, 4}, {8, 2}};
  learn::AuvNet net(options);
  const learn::ShapeCode code = net->encode(torch::rand({5, 16, 16, 16}));
  const torch::Tensor masks = net->forward(code, torch::rand({300, 3}) - 0.5, torch::randn({300, 3})).masks;
  ASSERT_EQ(masks.size(1), 3);
  EXPECT_TRUE(torch::allclose(masks.sum(1), torch::ones({300}), 1e-5, 1e-6));
  // The zero last bias and small inputs: every chart starts near 1 / 3, none is favoured.
  EXPECT_NEAR(masks.mean().item<float>(), 1.0f / 3.0f, 1e-5);
  options.generators = {{16, 4}};
  EXPECT_THROW(learn::AuvNet{options}, learn::LearnError);
}

TEST(Model, SplitFirstLayerEqualsTheConcatenatedInput) {
  torch::manual_seed(2);
  learn::ConditionedMlp mlp(3, 5, 16, 2, 2);
  const torch::Tensor p = torch::randn({7, 3}), z = torch::randn({5});
  // The same first layer as one Linear over [p, z].
  torch::nn::Linear joint(8, 16);
  {
    torch::NoGradGuard no_grad;
    joint->weight.copy_(torch::cat({mlp->point_in->weight, mlp->code_in->weight}, 1));
    joint->bias.copy_(mlp->point_in->bias);
  }
  torch::Tensor x = torch::leaky_relu(joint->forward(torch::cat({p, z.expand({7, 5})}, 1)), 0.02);
  x = torch::leaky_relu(mlp->hidden_layers[0]->as<torch::nn::Linear>()->forward(x), 0.02);
  EXPECT_TRUE(torch::allclose(mlp->out->forward(x), mlp->forward(p, z), 1e-5, 1e-6));
}

TEST(Model, InconsistentSizesAreRejected) {
  learn::ModelOptions options = auvnet::test::tiny_model(16);
  options.generators.push_back({8, 2});
  EXPECT_THROW({ learn::AuvNet net(options); }, learn::LearnError);  // three generators, two charts
  options = auvnet::test::tiny_model(18);                    // 18 is not a multiple of 2^2
  EXPECT_THROW({ learn::AuvNet net(options); }, learn::LearnError);
}

TEST(Model, GeneratorsReadTheFrequencyBandsOfUv) {
  torch::manual_seed(2);
  learn::ModelOptions options = auvnet::test::tiny_model(16);
  options.generator_octaves = 3;
  learn::AuvNet net(options);
  EXPECT_EQ(net->band_progress(), 3);  // all open unless a schedule says otherwise
  const learn::ShapeCode code = net->encode(torch::rand({5, 16, 16, 16}));
  const torch::Tensor points = torch::rand({50, 3}) - 0.5, normals = torch::randn({50, 3});
  const learn::AuvNetOutput out = net->forward(code, points, normals);
  EXPECT_TRUE(torch::equal(out.channels[0], net->render_chart(0, out.uv, code)));
  // Shutting the bands changes every chart's output but not the map: the generators read them.
  net->set_band_progress(0);
  const learn::AuvNetOutput shut = net->forward(code, points, normals);
  EXPECT_TRUE(torch::equal(shut.uv, out.uv));
  for (size_t k = 0; k < 2; ++k) EXPECT_FALSE(torch::allclose(shut.channels[k], out.channels[k])) << "chart " << k;
  options.generator_octaves = 17;
  EXPECT_THROW(learn::AuvNet{options}, learn::LearnError);
}
