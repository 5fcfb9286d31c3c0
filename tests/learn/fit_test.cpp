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
