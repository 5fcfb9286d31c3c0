// The same fit of one shape in each precision, from the same initial parameters and batches: the
// loss reached and the time per step, so that a reduced precision is seen to train as fp32 does.
//   precision_fit --dataset DIR [--preset cpu-small] [--shape NAME] [--steps 500] [--threads T]
//                 [--precisions fp32,bf16]
// Every step uses the weights of the preset's first stage (prior on). Prints the mean weighted
// loss of every 50 steps, and of the last 50 against fp32's.
#include <CLI/CLI.hpp>
#include <torch/torch.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "auvnet/common/stopwatch.h"
#include "auvnet/learn/cpu_allocator.h"
#include "auvnet/learn/error.h"
#include "auvnet/learn/io/preset_file.h"
#include "auvnet/learn/io/training_set_file.h"
#include "auvnet/learn/trainer.h"
#include "median.h"

namespace learn = auvnet::learn;

namespace {

using auvnet::bench::median;

constexpr int kWindow = 50;  // steps per printed mean

struct Fit {
  std::vector<double> losses, seconds;
};

Fit fit(const learn::LearnPreset& preset, learn::TrainingOptions training, const learn::TrainingShape& shape, int steps) {
  learn::Trainer trainer(preset.model, training, preset.schedule, {shape}, torch::kCPU);
  const learn::LossWeights& weights = preset.schedule.stages.front().weights;
  Fit f;
  for (int s = 0; s < steps; ++s) {
    const auvnet::Stopwatch clock;
    f.losses.push_back(trainer.step(trainer.shapes()[0], weights, static_cast<std::uint64_t>(s)).total(weights).item<double>());
    f.seconds.push_back(clock.elapsed());
    if ((s + 1) % kWindow == 0) {
      double sum = 0;
      for (int i = s + 1 - kWindow; i <= s; ++i) sum += f.losses[static_cast<size_t>(i)];
      std::printf("  %s steps %4d-%4d: mean loss %.6f\n", learn::precision_name(training.precision).c_str(),
                  s + 2 - kWindow, s + 1, sum / kWindow);
      std::fflush(stdout);
    }
  }
  return f;
}

double tail_mean(const std::vector<double>& v) {
  const size_t n = std::min<size_t>(kWindow, v.size());
  double sum = 0;
  for (size_t i = v.size() - n; i < v.size(); ++i) sum += v[i];
  return sum / static_cast<double>(n);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The same one-shape fit in each precision: loss and seconds per step"};
  std::string dataset, preset_name = "cpu-small", shape_name, precisions = "fp32,bf16";
  int steps = 500, threads = 2;
  app.add_option("--dataset", dataset, "dataset folder made by auv-preprocess")->required();
  app.add_option("--preset", preset_name, "learner preset (name or .toml)")->capture_default_str();
  app.add_option("--shape", shape_name, "shape to fit (default: the dataset's first)");
  app.add_option("--steps", steps, "steps per precision")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "CPU threads for LibTorch")->capture_default_str();
  app.add_option("--precisions", precisions, "comma-separated; the first is the reference")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    torch::set_num_threads(threads);
    learn::use_caching_cpu_allocator();  // as auv-fit does
    const learn::LearnPreset preset = learn::load_learn_preset(preset_name);
    std::vector<learn::TrainingShape> shapes = learn::load_training_set(dataset);
    learn::check_training_set(shapes, preset.model, dataset);
    const auto shape = shape_name.empty() ? shapes.begin()
                                          : std::find_if(shapes.begin(), shapes.end(),
                                                         [&](const learn::TrainingShape& s) { return s.name == shape_name; });
    if (shape == shapes.end()) throw learn::LearnError(dataset + ": no shape named '" + shape_name + "'");
    std::printf("preset %s, shape %s, %d steps, %d threads\n", preset.name.c_str(), shape->name.c_str(), steps,
                torch::get_num_threads());
    std::vector<std::pair<std::string, Fit>> fits;
    std::stringstream list(precisions);
    for (std::string name; std::getline(list, name, ',');) {
      learn::TrainingOptions training = preset.training;
      training.precision = learn::parse_precision(name);
      fits.emplace_back(name, fit(preset, training, *shape, steps));
    }
    const double reference = tail_mean(fits.front().second.losses);
    for (const auto& [name, f] : fits) {
      std::printf("%s: mean loss of the last %d steps %.6f (%+.2f%% against %s), median %.4f s per step\n", name.c_str(),
                  kWindow, tail_mean(f.losses), 100 * (tail_mean(f.losses) / reference - 1), fits.front().first.c_str(),
                  median(f.seconds));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "precision_fit: %s\n", e.what());
    return 1;
  }
  return 0;
}
