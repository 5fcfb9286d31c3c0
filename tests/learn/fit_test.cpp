#include "auvnet/learn/io/fit.h"

#include <gtest/gtest.h>

#include <fstream>

#include "auvnet/learn/error.h"
#include "test_meshes.h"
#include "tiny_preset.h"

namespace learn = auvnet::learn;
namespace fs = std::filesystem;

namespace {

int lines(const fs::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

// The tiny run's inputs with a preset whose first stage has a 1-epoch prior and min_prior_steps = 4.
learn::FitOptions tiny_run_with_prior_minimum(const auvnet::test::ScratchDir& dir) {
  learn::FitOptions options = auvnet::test::write_tiny_run_inputs(dir);
  std::string preset = auvnet::test::kTinyPreset;
  preset.replace(preset.find("weights = { color = 1, normal = 0.1, xyz = 10"), 0, "prior_epochs = 1\n");
  preset.replace(preset.find("checkpoint_every = 1"), 0, "min_prior_steps = 4\n");
  auvnet::test::write_file(dir / "steps.toml", preset);
  options.preset = (dir / "steps.toml").string();
  return options;
}

}  // namespace

TEST(Fit, WritesARunAndResumesIt) {
  auvnet::test::ScratchDir dir;
  const learn::FitOptions options = auvnet::test::write_tiny_run_inputs(dir);
  int epochs = 0;
  learn::FitCallbacks callbacks;
  callbacks.on_epoch = [&](const learn::EpochReport&) { ++epochs; };
  callbacks.should_stop = [&] { return epochs == 1; };
  EXPECT_EQ(learn::fit(options, callbacks), learn::FitResult::stopped);
  EXPECT_TRUE(fs::exists(learn::checkpoint_file(options.run)));
  EXPECT_EQ(lines(options.run / "losses.jsonl"), 1);
  EXPECT_TRUE(fs::exists(options.run / "previews/epoch-0001-chart-1.png"));
  EXPECT_EQ(auvnet::test::read_file(learn::preset_copy(options.run)), auvnet::test::kTinyPreset);

  // A new run into a folder that holds one is refused, and the run is left as it was.
  EXPECT_THROW(learn::fit(options, {}), learn::LearnError);
  EXPECT_EQ(lines(options.run / "losses.jsonl"), 1);

  learn::FitOptions resume;
  resume.run = options.run;
  resume.resume = true;
  EXPECT_EQ(learn::fit(resume, {}), learn::FitResult::finished);
  EXPECT_EQ(lines(options.run / "losses.jsonl"), 2);
  EXPECT_TRUE(fs::exists(options.run / "previews/epoch-0002-chart-0.png"));

  resume.preset = "shapenet-cars";  // not the preset the run was made with
  EXPECT_THROW(learn::fit(resume, {}), learn::LearnError);
}

TEST(Fit, ThePriorsMinimumCountsStepsSoSeveralShapesAStepLengthenItInEpochs) {
  auvnet::test::ScratchDir dir;
  learn::FitOptions options = tiny_run_with_prior_minimum(dir);
  for (const int shapes_per_step : {1, 2}) {
    options.run = dir / ("run-" + std::to_string(shapes_per_step));
    options.shapes_per_step = shapes_per_step;
    std::string said;
    learn::FitCallbacks callbacks;
    callbacks.message = [&](const std::string& line) { said += line + "\n"; };
    ASSERT_EQ(learn::fit(options, callbacks), learn::FitResult::finished);
    // Two shapes: 4 steps are 2 epochs at one shape a step, 4 at two (one step an epoch).
    const int prior_epochs = shapes_per_step == 1 ? 2 : 4;
    EXPECT_NE(said.find("the prior runs " + std::to_string(prior_epochs) + " epochs instead of 1"), std::string::npos)
        << said;
    EXPECT_EQ(lines(options.run / "losses.jsonl"), prior_epochs + 1);
  }
}

TEST(Fit, TheOptionsMinimumOfPriorStepsReplacesThePresetsAndIsKeptOnResume) {
  auvnet::test::ScratchDir dir;
  learn::FitOptions options = tiny_run_with_prior_minimum(dir);
  options.min_prior_steps = 6;  // 3 epochs of the two shapes instead of the preset's 2
  std::string said;
  learn::FitCallbacks callbacks;
  callbacks.message = [&](const std::string& line) { said += line + "\n"; };
  callbacks.should_stop = [&] { return lines(options.run / "losses.jsonl") >= 2; };
  ASSERT_EQ(learn::fit(options, callbacks), learn::FitResult::stopped);
  EXPECT_NE(said.find("the prior runs 3 epochs instead of 1: at least 6 steps"), std::string::npos) << said;
  // Resumed without the option, the run keeps its own: 3 + 1 epochs in all.
  learn::FitOptions resume;
  resume.run = options.run;
  resume.resume = true;
  ASSERT_EQ(learn::fit(resume, {}), learn::FitResult::finished);
  EXPECT_EQ(lines(options.run / "losses.jsonl"), 4);
}

TEST(Fit, ARankOutsideItsGroupIsRefusedBeforeAnythingIsWritten) {
  auvnet::test::ScratchDir dir;
  learn::FitOptions options = auvnet::test::write_tiny_run_inputs(dir);
  options.group = learn::ProcessGroupOptions{};
  options.group->rank = 1;  // of a group of one: no connection is opened for it, and still checked
  try {
    learn::fit(options, {});
    ADD_FAILURE() << "rank 1 of 1 accepted";
  } catch (const learn::LearnError& e) {
    EXPECT_NE(std::string(e.what()).find("rank 1 is not in a group of 1"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(options.run));
}
