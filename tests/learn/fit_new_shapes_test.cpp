#include "auvnet/learn/io/fit_new_shapes.h"

#include <gtest/gtest.h>

#include "auvnet/learn/error.h"
#include "auvnet/learn/io/trained_model.h"
#include "test_meshes.h"
#include "tiny_preset.h"

namespace learn = auvnet::learn;
namespace fs = std::filesystem;

namespace {

std::vector<torch::Tensor> generator_parameters(const learn::AuvNet& model) {
  std::vector<torch::Tensor> all;
  for (const learn::BasisGenerator& g : model->generators) {
    for (const torch::Tensor& p : g->parameters()) all.push_back(p.detach().clone());
  }
  return all;
}

}  // namespace

TEST(FitNewShapes, LeavesTheRunAloneAndKeepsItsTextureBasis) {
  auvnet::test::ScratchDir dir;
  const learn::FitOptions run = auvnet::test::write_tiny_run_inputs(dir);
  auvnet::test::write_plain_obj(dir / "new/wide.obj", auvnet::test::box({0, 0, 0}, {2, 1, 3}));
  auvnet::test::preprocess_for_tiny_preset(dir / "new", dir / "new-data");
  ASSERT_EQ(learn::fit(run, {}), learn::FitResult::finished);
  const std::string checkpoint_before = auvnet::test::read_file(learn::checkpoint_file(run.run));

  learn::NewShapesFitOptions options;
  options.run = run.run;
  options.dataset = dir / "new-data";
  options.out = dir / "fit";
  options.epochs = 2;
  options.textured = false;
  std::vector<learn::EpochReport> reports;
  learn::FitCallbacks callbacks;
  callbacks.on_epoch = [&](const learn::EpochReport& r) { reports.push_back(r); };
  ASSERT_EQ(learn::fit_new_shapes(options, callbacks), learn::FitResult::finished);

  ASSERT_EQ(reports.size(), 2u);
  EXPECT_EQ(auvnet::test::read_file(learn::checkpoint_file(run.run)), checkpoint_before);  // the run untouched
  const learn::TrainedModel base = learn::load_trained_model(run.run), fitted = learn::load_trained_model(options.out);
  EXPECT_EQ(fitted.dataset, fs::absolute(options.dataset).lexically_normal());
  const auto before = generator_parameters(base.model), after = generator_parameters(fitted.model);
  ASSERT_EQ(before.size(), after.size());
  for (size_t i = 0; i < before.size(); ++i) EXPECT_TRUE(torch::equal(before[i], after[i])) << "generator tensor " << i;
  EXPECT_FALSE(torch::equal(base.model->uv_mapper->parameters()[0], fitted.model->uv_mapper->parameters()[0]));

  // The fit's folder now holds a run: a second fit into it is refused, as is the run itself.
  EXPECT_THROW(learn::fit_new_shapes(options, {}), learn::LearnError);
  options.out = run.run;
  EXPECT_THROW(learn::fit_new_shapes(options, {}), learn::LearnError);
}
