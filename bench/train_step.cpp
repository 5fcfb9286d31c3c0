// Seconds per training step of the learner at the reference sizes (one shape, N = 16,384 points,
// UV mapper 1024 wide, generators 1024/64 and 128/16, masker 512, z 256, 64^3 voxels, all five
// losses, an Adam step). Needs only LibTorch, so it also runs on a CUDA machine built with
// AUVNET_LEARN_ONLY.
//   train_step [--device cpu|cuda] [--threads T] [--steps S] [--warmup W] [--precision fp32|bf16|fp16]
//              [--trace FILE]   (one more step under the autograd profiler, as a Chrome trace)
// Also prints the process's peak resident memory (getrusage), the step's working set.
#include <sys/resource.h>
#include <torch/csrc/autograd/profiler_legacy.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "auvnet/common/stopwatch.h"
#include "auvnet/learn/cpu_allocator.h"
#include "auvnet/learn/trainer.h"
#include "median.h"

namespace learn = auvnet::learn;

namespace {

using auvnet::bench::median;

// A sphere of radius 0.45 sampled on a latitude-longitude grid, so each point's neighbours are
// known without a search: the 8 grid cells around it.
learn::TrainingShape grid_sphere(int rows, int cols, int resolution) {
  const int64_t n = static_cast<int64_t>(rows) * cols;
  const torch::Tensor theta = (torch::arange(rows).to(torch::kFloat) + 0.5) / rows * M_PI;
  const torch::Tensor phi = torch::arange(cols).to(torch::kFloat) / cols * 2 * M_PI;
  const auto grid = torch::meshgrid({theta, phi}, "ij");
  const torch::Tensor normals = torch::stack({grid[0].sin() * grid[1].cos(), grid[0].cos(), grid[0].sin() * grid[1].sin()}, 2)
                                    .reshape({n, 3});
  learn::TrainingShape s;
  s.name = "sphere";
  s.normals = normals;
  s.points = 0.45 * normals;
  s.colors = (normals + 1) / 2;
  std::vector<int64_t> lists(static_cast<size_t>(n * 8), -1);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      int k = 0;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          if ((dr == 0 && dc == 0) || r + dr < 0 || r + dr >= rows) continue;
          lists[static_cast<size_t>((r * cols + c) * 8 + k++)] = (r + dr) * cols + (c + dc + cols) % cols;
        }
      }
    }
  }
  s.neighbours = torch::tensor(lists).reshape({n, 8});
  s.neighbour_counts = torch::full({n}, 8.0);
  const torch::Tensor front = (normals.select(1, 1) > -0.5).to(torch::kFloat);
  s.prior_masks = torch::stack({front, 1 - front}, 1);
  s.prior_uv = torch::stack({s.points.select(1, 0), s.points.select(1, 2)}, 1);
  s.voxels = torch::zeros({5, resolution, resolution, resolution});
  const torch::Tensor cell = ((s.points + 0.5) * resolution).floor().to(torch::kInt64);
  s.voxels.index_put_({0, cell.select(1, 0), cell.select(1, 1), cell.select(1, 2)}, 1.0);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string device = "cpu";
  std::string precision = "fp32", trace;
  int threads = 0, steps = 10, warmup = 2;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--device")) device = argv[i + 1];
    else if (!std::strcmp(argv[i], "--threads")) threads = std::stoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--steps")) steps = std::stoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--warmup")) warmup = std::stoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--precision")) precision = argv[i + 1];
    else if (!std::strcmp(argv[i], "--trace")) trace = argv[i + 1];
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (threads > 0) torch::set_num_threads(threads);
  const learn::ModelOptions model;  // the reference sizes are the defaults
  learn::TrainingOptions options;   // N = 16384, M = 2048
  options.precision = learn::parse_precision(precision);
  const learn::Schedule schedule{{{1, {1, 0.1, 10, 10, 1}, -1}}};
  if (device == "cpu") learn::use_caching_cpu_allocator();  // as auv-fit does: the step measured is the fit's
  learn::Trainer trainer(model, options, schedule, {grid_sphere(256, 128, model.voxel_resolution)}, torch::Device(device));
  std::printf("device %s, %d threads, precision %s, N = %d points, M = %d anchors x %d neighbours\n", device.c_str(),
              torch::get_num_threads(), precision.c_str(), options.batch.points, options.batch.anchors, options.batch.neighbours_per_anchor);
  std::vector<double> seconds;
  double last_loss = 0;
  for (int s = 0; s < warmup + steps; ++s) {
    const auvnet::Stopwatch clock;
    const learn::LossTerms t = trainer.step(trainer.shapes()[0], schedule.stages[0].weights, static_cast<std::uint64_t>(s));
    last_loss = t.total(schedule.stages[0].weights).item<double>();  // waits for the device
    if (s >= warmup) seconds.push_back(clock.elapsed());
  }
  if (!trace.empty()) {
    const torch::autograd::profiler::RecordProfile profile(trace);
    (void)trainer.step(trainer.shapes()[0], schedule.stages[0].weights, 999).color.item<double>();
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("median %.3f s per step over %d steps (min %.3f, max %.3f), last loss %.6f, peak RSS %.0f MiB\n",
              median(seconds), steps, *std::min_element(seconds.begin(), seconds.end()),
              *std::max_element(seconds.begin(), seconds.end()), last_loss, usage.ru_maxrss / 1024.0);
  return 0;
}
