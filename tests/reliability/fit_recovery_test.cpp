// A run folder after things went wrong: a torn log line, a second process on the same folder, a
// preset integer that would wrap, a loss that turns NaN.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "message_of.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/learn/error.h"
#include "auvnet/learn/io/fit.h"
#include "auvnet/learn/io/preset_file.h"
#include "auvnet/learn/io/trained_model.h"
#include "test_meshes.h"
#include "tiny_preset.h"

namespace learn = auvnet::learn;
namespace fs = std::filesystem;
using auvnet::test::read_file;
using auvnet::test::write_file;

using auvnet::test::message_of;

namespace {

// Trains the tiny run's first epoch only (a checkpoint every epoch).
void first_epoch(const learn::FitOptions& options) {
  int epochs = 0;
  learn::FitCallbacks callbacks;
  callbacks.on_epoch = [&](const learn::EpochReport&) { ++epochs; };
  callbacks.should_stop = [&] { return epochs == 1; };
  ASSERT_EQ(learn::fit(options, callbacks), learn::FitResult::stopped);
}

learn::FitOptions resume_of(const learn::FitOptions& options) {
  learn::FitOptions resume;
  resume.run = options.run;
  resume.resume = true;
  return resume;
}

// Each test starts from the tiny run's inputs and a fit into DIR/run that has not begun.
class FitRecovery : public ::testing::Test {
 protected:
  void SetUp() override { options = auvnet::test::write_tiny_run_inputs(dir); }

  auvnet::test::ScratchDir dir;
  learn::FitOptions options;
};

// The log's lines without their timings (the one thing two runs may not share).
std::vector<nlohmann::json> untimed_log(const fs::path& run) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(read_file(run / "losses.jsonl"));
  for (std::string line; std::getline(in, line);) {
    lines.push_back(nlohmann::json::parse(line));
    lines.back().erase("seconds");
  }
  return lines;
}

}  // namespace

TEST_F(FitRecovery, ATornLastLogLineIsDroppedOnResume) {
  first_epoch(options);
  const fs::path log = options.run / "losses.jsonl";
  const std::string complete = read_file(log);
  // Killed while appending epoch 2's line: half of it on disk, no newline.
  write_file(log, complete + complete.substr(0, complete.size() / 2));
  std::vector<std::string> said;
  learn::FitCallbacks callbacks;
  callbacks.message = [&](const std::string& m) { said.push_back(m); };
  EXPECT_EQ(learn::fit(resume_of(options), callbacks), learn::FitResult::finished);
  const std::string resumed = read_file(log);
  EXPECT_EQ(resumed.substr(0, complete.size()), complete);
  EXPECT_EQ(std::count(resumed.begin(), resumed.end(), '\n'), 2);
  EXPECT_TRUE(std::any_of(said.begin(), said.end(), [](const std::string& m) {
    return m.find("last line is incomplete") != std::string::npos;
  }));
}

TEST_F(FitRecovery, ADamagedLogLineBeforeTheLastIsRefusedNamingTheFile) {
  first_epoch(options);
  const fs::path log = options.run / "losses.jsonl";
  const std::string complete = read_file(log);
  write_file(log, "{\"epoch\": \n" + complete);
  const std::string message = message_of<learn::LearnError>([&] { learn::fit(resume_of(options), {}); });
  EXPECT_NE(message.find("losses.jsonl: line 1"), std::string::npos) << message;
  EXPECT_EQ(read_file(log), "{\"epoch\": \n" + complete);  // left for the user to look at
}

TEST_F(FitRecovery, ASecondProcessOnTheSameRunFolderIsRefused) {
  fs::create_directories(options.run);
  // Another auv-fit holding the folder: its lock, taken through a descriptor of its own.
  const int other = ::open((options.run / ".lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(other, 0);
  ASSERT_EQ(::flock(other, LOCK_EX | LOCK_NB), 0);
  const std::string message = message_of<learn::LearnError>([&] { learn::fit(options, {}); });
  EXPECT_NE(message.find("another process is training in this run folder"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(options.run / "run.json"));
  ::close(other);  // the other process ends: the folder is free again
  first_epoch(options);
  EXPECT_TRUE(fs::exists(learn::checkpoint_file(options.run)));
}

TEST_F(FitRecovery, TheCheckpointsTemporaryFileOfAKilledFitIsRemoved) {
  first_epoch(options);
  write_file(options.run / ".checkpoint.pt.tmp", "7 MB of a checkpoint, once");
  EXPECT_EQ(learn::fit(resume_of(options), {}), learn::FitResult::finished);
  EXPECT_FALSE(fs::exists(options.run / ".checkpoint.pt.tmp"));
}

// An epoch's log line that cannot be written (here the log becomes a folder after epoch 1; a full
// disk fails the same write) stops the fit with an error naming the log.
TEST_F(FitRecovery, ALogLineThatCannotBeWrittenStopsTheFitNamingTheLog) {
  learn::FitCallbacks callbacks;
  callbacks.on_epoch = [&](const learn::EpochReport& report) {
    if (report.epoch != 0) return;
    fs::remove(options.run / "losses.jsonl");
    fs::create_directory(options.run / "losses.jsonl");
  };
  const std::string message = message_of<learn::LearnError>([&] { learn::fit(options, callbacks); });
  EXPECT_NE(message.find((options.run / "losses.jsonl").string() + ": cannot append epoch 2's losses"), std::string::npos)
      << message;
}

TEST_F(FitRecovery, ALossThatTurnsNanStopsTheFitAndKeepsTheLastCheckpoint) {
  first_epoch(options);
  const std::string checkpoint = read_file(learn::checkpoint_file(options.run));
  // Points far out (finite, so the dataset reader takes them): the squared distances overflow and
  // the next step's loss is no longer a number.
  for (const auvnet::geometry::ManifestEntry& entry : auvnet::geometry::read_manifest(options.dataset)) {
    auvnet::geometry::ShapeRecord record = auvnet::geometry::read_shape(options.dataset / entry.file);
    record.cloud.points *= 1e20f;
    auvnet::geometry::write_shape(options.dataset / entry.file, record);
  }
  const std::string message = message_of<learn::LearnError>([&] { learn::fit(resume_of(options), {}); });
  EXPECT_NE(message.find("the loss is not a finite number"), std::string::npos) << message;
  EXPECT_EQ(read_file(learn::checkpoint_file(options.run)), checkpoint);
}

TEST_F(FitRecovery, StoppedMidEpochAndResumedGivesTheStraightRunsParameters) {
  torch::set_num_threads(1);  // the same reduction order in every step of both runs
  learn::FitOptions straight = options;
  straight.run = dir / "straight";
  ASSERT_EQ(learn::fit(straight, {}), learn::FitResult::finished);

  // Stopped after the first of epoch 2's two steps, as Ctrl-C stops auv-fit: the checkpoint keeps
  // the step and the epoch's half-summed losses, and the resume goes on from that step.
  int steps = 0;
  learn::FitCallbacks stop;
  stop.on_step = [&](int, int, int, int) { ++steps; };
  stop.should_stop = [&] { return steps == 3; };
  ASSERT_EQ(learn::fit(options, stop), learn::FitResult::stopped);
  std::vector<std::string> said;
  learn::FitCallbacks resumed;
  resumed.message = [&](const std::string& m) { said.push_back(m); };
  ASSERT_EQ(learn::fit(resume_of(options), resumed), learn::FitResult::finished);
  EXPECT_NE(std::find(said.begin(), said.end(), "resuming at epoch 2, step 1"), said.end());

  const learn::TrainedModel a = learn::load_trained_model(straight.run), b = learn::load_trained_model(options.run);
  const auto expected = a.model->named_parameters(), got = b.model->named_parameters();
  ASSERT_EQ(expected.size(), got.size());
  for (const auto& item : expected) EXPECT_TRUE(torch::equal(item.value(), got[item.key()])) << item.key();
  EXPECT_EQ(untimed_log(options.run), untimed_log(straight.run));  // epoch 2's losses summed over both processes
}

TEST(PresetIntegers, ValuesThatWouldWrapAreRefused) {
  auvnet::test::ScratchDir dir;
  std::string preset = auvnet::test::kTinyPreset;
  preset.replace(preset.find("epochs = 1"), 10, "epochs = 4294967297");
  write_file(dir / "wraps.toml", preset);
  const std::string message = message_of<learn::LearnError>([&] { learn::load_learn_preset((dir / "wraps.toml").string()); });
  EXPECT_NE(message.find("'epochs' must be at most 2147483647"), std::string::npos) << message;

  preset = auvnet::test::kTinyPreset;
  preset.replace(preset.find("encoder_channels = [4, 8]"), 25, "encoder_channels = [4, 8589934600]");
  write_file(dir / "wraps.toml", preset);
  EXPECT_NE(message_of<learn::LearnError>([&] { learn::load_learn_preset((dir / "wraps.toml").string()); }).find("encoder_channels"),
            std::string::npos);
}
