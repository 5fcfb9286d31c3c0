// The step's fast paths against straightforward ones: linear() (a oneDNN matmul forward, oneDNN
// sgemm gradients) against torch::linear and against the whole model in float64 (which takes
// torch::linear), and the bf16 step against the fp32 step.
#include <gtest/gtest.h>

#include "auvnet/learn/error.h"
#include "auvnet/learn/linear.h"
#include "auvnet/learn/losses.h"
#include "auvnet/learn/trainer.h"
#include "synthetic_shapes.h"

namespace learn = auvnet::learn;

namespace {

// |a - b| / |b| over all elements.
double relative_error(const torch::Tensor& a, const torch::Tensor& b) {
  return ((a.to(torch::kDouble) - b.to(torch::kDouble)).norm() / b.to(torch::kDouble).norm().clamp_min(1e-30)).item<double>();
}

learn::TrainingOptions options_for(learn::Precision precision) {
  learn::TrainingOptions options;
  options.batch = {1024, 64, 4};
  options.seed = 5;
  options.precision = precision;
  return options;
}

learn::ModelOptions wide_tiny_model() {
  learn::ModelOptions model = auvnet::test::tiny_model(16);
  model.uv_mapper_width = 64;  // wide enough that bf16 rounding is averaged as at the real sizes
  model.generators = {{64, 8}, {32, 4}};
  return model;
}

}  // namespace

TEST(FastPath, OnednnLinearMatchesLinear) {
  if (!learn::has_onednn_linear()) GTEST_SKIP() << "built without oneDNN";
  torch::manual_seed(1);
  for (const learn::Activation activation : {learn::Activation::none, learn::Activation::leaky_relu}) {
    for (const bool with_bias : {true, false}) {
      for (const int64_t rows : {1, 3, 1041}) {
        const std::string where = std::to_string(rows) + " rows, bias " + std::to_string(with_bias) + ", activation " +
                                  std::to_string(static_cast<int>(activation));
        const torch::Tensor w0 = torch::randn({24, 40}), b0 = torch::randn({24});
        // A transposed (not contiguous) input, as a caller may hand in.
        const torch::Tensor x = torch::randn({40, rows}).t();
        const torch::Tensor upstream = torch::randn({rows, 24});
        auto run = [&](bool onednn) {
          const torch::Tensor input = x.clone().requires_grad_(), weight = w0.clone().requires_grad_();
          const torch::Tensor bias_leaf = b0.clone().requires_grad_();
          // A computed bias, as the conditioned MLP's first layer passes (bias + code term).
          const torch::Tensor bias = with_bias ? bias_leaf * 2 : torch::Tensor();
          torch::Tensor y;
          if (onednn) {
            y = learn::onednn_linear(input, weight, bias, activation);
          } else {
            y = torch::linear(input, weight, bias);
            if (activation == learn::Activation::leaky_relu) y = torch::leaky_relu(y, learn::kLeakySlope);
          }
          (y * upstream).sum().backward();
          std::vector<torch::Tensor> values{y.detach(), input.grad(), weight.grad()};
          if (with_bias) values.push_back(bias_leaf.grad());
          return values;
        };
        const auto fast = run(true), plain = run(false);
        const char* names[] = {"output", "input gradient", "weight gradient", "bias gradient"};
        for (size_t i = 0; i < fast.size(); ++i) {
          ASSERT_TRUE(fast[i].defined()) << names[i] << ", " << where;
          EXPECT_EQ(fast[i].sizes(), plain[i].sizes()) << names[i] << ", " << where;
          EXPECT_LT(relative_error(fast[i], plain[i]), 1e-5) << names[i] << ", " << where;
        }
        EXPECT_TRUE(fast[0].is_contiguous());
        if (activation == learn::Activation::leaky_relu) EXPECT_LT(fast[0].min().item<float>(), 0.0f) << "slope kept";
      }
    }
  }
}

TEST(FastPath, OnednnLinearSkipsGradientsNobodyNeeds) {
  if (!learn::has_onednn_linear()) GTEST_SKIP() << "built without oneDNN";
  torch::nn::Linear layer(8, 4);
  layer->bias.requires_grad_(false);
  const torch::Tensor x = torch::randn({600, 8});  // needs no gradient
  learn::onednn_linear(x, layer->weight, layer->bias).sum().backward();
  EXPECT_FALSE(x.grad().defined());
  EXPECT_FALSE(layer->bias.grad().defined());
  ASSERT_TRUE(layer->weight.grad().defined());
  EXPECT_LT(relative_error(layer->weight.grad(), torch::ones({4, 1}).mm(x.sum(0, true))), 1e-5);
}

TEST(FastPath, ModelLossesAndGradientsMatchFloat64) {
  const learn::TrainingShape shape = auvnet::test::ellipsoid("round", 1500, {0.45f, 0.3f, 0.4f}, 16, 1);
  const learn::LossWeights weights{1, 0.1, 10, 10, 1};
  const learn::Batch batch = learn::sample_batch(shape, options_for(learn::Precision::fp32).batch, 7);
  torch::manual_seed(2);
  learn::AuvNet model(wide_tiny_model());
  auto run = [&](torch::ScalarType type) {
    model->to(type);
    model->zero_grad();
    learn::TrainingShape s = shape;
    for (torch::Tensor* t : {&s.points, &s.normals, &s.colors, &s.voxels, &s.prior_masks, &s.prior_uv}) *t = t->to(type);
    learn::Batch b = batch;
    b.neighbour_valid = b.neighbour_valid.to(type);
    b.anchor_weight = b.anchor_weight.to(type);
    const learn::BatchTargets truth = learn::BatchTargets::gather(s, b);
    const learn::LossTerms terms = learn::compute_losses(model->forward(model->encode(s.voxels), truth.points, truth.normals), truth, b, true);
    const torch::Tensor total = terms.total(weights);
    total.backward();
    std::vector<torch::Tensor> values{total.detach()};
    for (const torch::Tensor& p : model->parameters()) values.push_back(p.grad().clone());
    return values;
  };
  const auto fast = run(torch::kFloat);   // linear() through oneDNN
  const auto exact = run(torch::kDouble); // torch::linear in float64
  EXPECT_LT(relative_error(fast[0], exact[0]), 1e-5) << "total loss";
  for (size_t i = 1; i < fast.size(); ++i) EXPECT_LT(relative_error(fast[i], exact[i]), 1e-3) << "gradient " << i;
}

TEST(FastPath, Bf16StepIsCloseToFp32Step) {
  const std::vector<learn::TrainingShape> shapes{auvnet::test::ellipsoid("round", 1500, {0.45f, 0.3f, 0.4f}, 16, 1)};
  const learn::Schedule schedule{{{1, {1, 0.1, 10, 10, 1}, -1}}};
  learn::Trainer fp32(wide_tiny_model(), options_for(learn::Precision::fp32), schedule, shapes, torch::kCPU);
  learn::Trainer bf16(wide_tiny_model(), options_for(learn::Precision::bf16), schedule, shapes, torch::kCPU);
  const learn::LossWeights& w = schedule.stages[0].weights;
  const double exact = fp32.step(fp32.shapes()[0], w, 3).total(w).item<double>();
  const double reduced = bf16.step(bf16.shapes()[0], w, 3).total(w).item<double>();
  EXPECT_NEAR(reduced, exact, 0.02 * exact);
  // The gradients the two steps took (kept after the step), all parameters as one vector.
  std::vector<torch::Tensor> a, b;
  for (const torch::Tensor& p : fp32.model()->parameters()) a.push_back(p.grad().flatten());
  for (const torch::Tensor& p : bf16.model()->parameters()) b.push_back(p.grad().flatten());
  const double gradient_error = relative_error(torch::cat(b), torch::cat(a));
  EXPECT_LT(gradient_error, 0.05);
  // ... and not equal: a bf16 setting that left the products in fp32 would pass the bounds above.
  // bf16 keeps 8 bits of mantissa, so its products differ from fp32's in the third digit.
  EXPECT_GT(gradient_error, 1e-4);
  EXPECT_NE(reduced, exact);
  for (const torch::Tensor& p : bf16.model()->parameters()) EXPECT_EQ(p.scalar_type(), torch::kFloat);
}

TEST(FastPath, Fp16NeedsCuda) {
  auto fp16_on_cpu = [] {
    const learn::Schedule schedule{{{1, {}, -1}}};
    learn::Trainer(wide_tiny_model(), options_for(learn::Precision::fp16), schedule,
                   {auvnet::test::ellipsoid("round", 1500, {0.45f, 0.3f, 0.4f}, 16, 1)}, torch::kCPU);
  };
  EXPECT_THROW(fp16_on_cpu(), learn::LearnError);
  EXPECT_EQ(learn::parse_precision("bf16"), learn::Precision::bf16);
  EXPECT_THROW(learn::parse_precision("fp8"), learn::LearnError);
}
