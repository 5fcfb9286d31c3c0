#pragma once
// The fit that the data-parallel test runs on each rank (data_parallel_rank) and in one process
// (data_parallel_test): four small synthetic shapes, a tiny model, two epochs of a two-stage
// schedule, one thread (so each shape's gradient is computed the same way everywhere).
#include <memory>
#include <vector>

#include "auvnet/learn/trainer.h"
#include "synthetic_shapes.h"

namespace auvnet::test {

inline std::vector<learn::TrainingShape> data_parallel_shapes() {
  std::vector<learn::TrainingShape> shapes;
  for (int i = 0; i < 5; ++i) {  // five: the last step of each epoch has fewer shapes than the others
    const float squash = 0.15f + 0.05f * static_cast<float>(i);
    shapes.push_back(ellipsoid("shape-" + std::to_string(i), 600, {0.45f, squash, 0.35f}, 16, static_cast<std::uint64_t>(i + 1)));
  }
  return shapes;
}

inline std::unique_ptr<learn::Trainer> data_parallel_trainer(int shapes_per_step,
                                                             std::shared_ptr<learn::DataParallel> parallel) {
  learn::TrainingOptions options;
  options.learning_rate = 5e-3;
  options.batch = {256, 32, 4};
  options.seed = 11;
  options.shapes_per_step = shapes_per_step;
  const learn::Schedule schedule{{{1, {1, 0.5, 10, 10, 1}, -1}, {1, {1, 0.5, 1, 1, 0}, -1}}};
  return std::make_unique<learn::Trainer>(tiny_model(16), options, schedule, data_parallel_shapes(), torch::kCPU,
                                          std::move(parallel));
}

}  // namespace auvnet::test
