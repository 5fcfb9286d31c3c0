// One rank of the data-parallel test (data_parallel_test.cpp starts two): trains the fit of
// data_parallel_setup.h as rank R of N and saves the trained parameters to FILE.
// Usage: data_parallel_rank RANK WORLD_SIZE PORT FILE [DIE_AFTER_STEPS]
//   DIE_AFTER_STEPS: exit abruptly (as a killed process would) after that many steps.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "auvnet/learn/error.h"
#include "data_parallel_setup.h"

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s RANK WORLD_SIZE PORT FILE [DIE_AFTER_STEPS]\n", argv[0]);
    return 2;
  }
  torch::set_num_threads(1);
  auvnet::learn::ProcessGroupOptions group;
  group.rank = std::atoi(argv[1]);
  group.world_size = std::atoi(argv[2]);
  group.master_port = std::atoi(argv[3]);
  group.timeout = std::chrono::seconds(20);
  const int die_after = argc > 5 ? std::atoi(argv[5]) : -1;
  try {
    auto trainer = auvnet::test::data_parallel_trainer(1, std::make_shared<auvnet::learn::DataParallel>(group));
    int steps = 0;
    auvnet::learn::TrainCallbacks callbacks;
    callbacks.on_step = [&](int, int) {
      if (++steps == die_after) std::_Exit(3);
    };
    trainer->train(callbacks);
    torch::save(trainer->model()->parameters(), argv[4]);
  } catch (const auvnet::learn::LearnError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
