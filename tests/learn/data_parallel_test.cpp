// Data-parallel training (issue 20): two real processes on 127.0.0.1 (data_parallel_rank), each
// bounded in time, against one process trained on the union of their shapes.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "auvnet/learn/error.h"
#include "data_parallel_setup.h"

extern char** environ;

namespace learn = auvnet::learn;
namespace fs = std::filesystem;

// Named, not anonymous: the unity build puts this file beside other tests' helpers.
namespace data_parallel_test {

// A TCP port nothing listens on now (the kernel's choice for port 0).
int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address);
  socklen_t size = sizeof address;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&address), &size);
  ::close(s);
  return ntohs(address.sin_port);
}

struct Rank {
  pid_t pid = -1;
  fs::path output;  // its stdout and stderr
};

Rank start_rank(int rank, int world, int port, const fs::path& parameters, const fs::path& folder, int die_after = -1) {
  Rank r;
  r.output = folder / ("rank-" + std::to_string(rank) + ".txt");
  std::vector<std::string> args{AUVNET_DATA_PARALLEL_RANK, std::to_string(rank), std::to_string(world),
                                std::to_string(port), parameters.string()};
  if (die_after > 0) args.push_back(std::to_string(die_after));
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, r.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  EXPECT_EQ(posix_spawn(&r.pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return r;
}

// The rank's exit status, or -1 after killing it when it has not ended within `limit`.
int wait_for(const Rank& r, std::chrono::seconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (::waitpid(r.pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(r.pid, SIGKILL);
      ::waitpid(r.pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<torch::Tensor> trained_alone(int shapes_per_step) {
  auto trainer = auvnet::test::data_parallel_trainer(shapes_per_step, nullptr);
  trainer->train({});
  std::vector<torch::Tensor> parameters;
  for (const torch::Tensor& p : trainer->model()->parameters()) parameters.push_back(p.detach().clone());
  return parameters;
}

double largest_difference(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
  EXPECT_EQ(a.size(), b.size());
  double largest = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) largest = std::max(largest, (a[i] - b[i]).abs().max().item<double>());
  return largest;
}

fs::path scratch(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("auvnet-data-parallel-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

}  // namespace data_parallel_test

namespace dp = data_parallel_test;

TEST(DataParallel, TwoRanksKeepEqualParametersAndMatchOneProcessOnTheUnionOfTheirShapes) {
  torch::set_num_threads(1);
  const fs::path folder = dp::scratch("match");
  const int port = dp::free_port();
  const dp::Rank first = dp::start_rank(0, 2, port, folder / "rank-0.pt", folder);
  const dp::Rank second = dp::start_rank(1, 2, port, folder / "rank-1.pt", folder);
  ASSERT_EQ(dp::wait_for(first, std::chrono::seconds(60)), 0) << dp::text_of(first.output);
  ASSERT_EQ(dp::wait_for(second, std::chrono::seconds(60)), 0) << dp::text_of(second.output);
  std::vector<torch::Tensor> rank0, rank1;
  torch::load(rank0, (folder / "rank-0.pt").string());
  torch::load(rank1, (folder / "rank-1.pt").string());
  EXPECT_EQ(dp::largest_difference(rank0, rank1), 0.0);  // the same steps from the same summed gradients

  // One process, two shapes per step: the same steps (within the order of float sums).
  const std::vector<torch::Tensor> together = dp::trained_alone(2), one_by_one = dp::trained_alone(1);
  EXPECT_LT(dp::largest_difference(rank0, together), 1e-5);
  // ... and not what one shape per step gives: the test sees the steps' grouping.
  EXPECT_GT(dp::largest_difference(rank0, one_by_one), 1e-3);
  fs::remove_all(folder);
}

TEST(DataParallel, ARankThatDiesStopsTheOtherWithAClearErrorInsteadOfAHang) {
  const fs::path folder = dp::scratch("dies");
  const int port = dp::free_port();
  const dp::Rank survivor = dp::start_rank(0, 2, port, folder / "rank-0.pt", folder);
  const dp::Rank dying = dp::start_rank(1, 2, port, folder / "rank-1.pt", folder, 1);
  EXPECT_EQ(dp::wait_for(dying, std::chrono::seconds(60)), 3);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(dp::wait_for(survivor, std::chrono::seconds(60)), 1) << dp::text_of(survivor.output);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  EXPECT_NE(dp::text_of(survivor.output).find("rank 0 of 2:"), std::string::npos) << dp::text_of(survivor.output);
  EXPECT_NE(dp::text_of(survivor.output).find("another rank stopped or cannot be reached"), std::string::npos);
  EXPECT_FALSE(fs::exists(folder / "rank-0.pt"));
  fs::remove_all(folder);
}

TEST(DataParallel, TheEnvironmentOfTorchrunAndTheMasterFlagAreReadAndCheckedByName) {
  ::unsetenv("WORLD_SIZE");
  EXPECT_FALSE(learn::process_group_from_environment().has_value());
  ::setenv("WORLD_SIZE", "4", 1);
  ::setenv("RANK", "3", 1);
  ::setenv("MASTER_ADDR", "node-a", 1);
  ::setenv("MASTER_PORT", "29511", 1);
  const auto group = learn::process_group_from_environment();
  ASSERT_TRUE(group.has_value());
  EXPECT_EQ(group->world_size, 4);
  EXPECT_EQ(group->rank, 3);
  EXPECT_EQ(group->master_address, "node-a");
  EXPECT_EQ(group->master_port, 29511);
  ::setenv("RANK", "4", 1);
  try {
    learn::process_group_from_environment();
    ADD_FAILURE() << "RANK 4 of 4 accepted";
  } catch (const learn::LearnError& e) {
    EXPECT_NE(std::string(e.what()).find("RANK='4'"), std::string::npos) << e.what();
  }
  ::unsetenv("MASTER_PORT");
  ::setenv("RANK", "0", 1);
  EXPECT_THROW(learn::process_group_from_environment(), learn::LearnError);
  for (const char* name : {"WORLD_SIZE", "RANK", "MASTER_ADDR"}) ::unsetenv(name);

  learn::ProcessGroupOptions options;
  learn::parse_master("10.0.0.2:4000", options);
  EXPECT_EQ(options.master_address, "10.0.0.2");
  EXPECT_EQ(options.master_port, 4000);
  EXPECT_THROW(learn::parse_master("10.0.0.2", options), learn::LearnError);
  EXPECT_THROW(learn::parse_master("host:70000", options), learn::LearnError);
}

TEST(DataParallel, ACheckpointStoppedInsideAnEpochRefusesAnotherNumberOfShapesPerStep) {
  torch::set_num_threads(1);
  const fs::path folder = dp::scratch("resume");
  auto pairs = auvnet::test::data_parallel_trainer(2, nullptr);
  int steps = 0;
  learn::TrainCallbacks callbacks;
  callbacks.should_stop = [&] { return steps == 1; };
  callbacks.on_step = [&](int, int) { ++steps; };
  EXPECT_FALSE(pairs->train(callbacks));
  pairs->save(folder / "mid-epoch.pt");
  EXPECT_EQ(pairs->steps_per_epoch(), 3);  // five shapes, two a step
  auto singles = auvnet::test::data_parallel_trainer(1, nullptr);
  try {
    singles->load(folder / "mid-epoch.pt");
    ADD_FAILURE() << "a mid-epoch checkpoint of 2 shapes per step resumed with 1";
  } catch (const learn::LearnError& e) {
    EXPECT_NE(std::string(e.what()).find("2 shapes per step"), std::string::npos) << e.what();
  }
  auto same = auvnet::test::data_parallel_trainer(2, nullptr);
  EXPECT_NO_THROW(same->load(folder / "mid-epoch.pt"));
  EXPECT_EQ(same->step_in_epoch(), 1);
  fs::remove_all(folder);
}

TEST(DataParallel, BucketsOfMixedTypesAndSizesComeBackIntoEachTensor) {
  learn::ProcessGroupOptions alone;  // a group of one: the sum of each value is itself
  alone.master_port = dp::free_port();
  learn::DataParallel group(alone);
  const torch::Tensor a = torch::arange(6, torch::kFloat32).reshape({3, 2}), b = torch::arange(5, torch::kFloat32) + 10,
                      c = torch::arange(2, torch::kFloat64) + 0.5, d = torch::full({4}, 7.0f);
  const std::vector<torch::Tensor> before{a.clone(), b.clone(), c.clone(), d.clone()};
  group.sum({a, b, c, d}, 24);  // a alone (24 bytes), then b, then c (another type), then d
  const std::vector<torch::Tensor> after{a, b, c, d};
  for (size_t i = 0; i < after.size(); ++i) EXPECT_TRUE(torch::equal(after[i], before[i])) << i;
  EXPECT_TRUE(group.any(true));
  EXPECT_FALSE(group.any(false));
}
