// auv-fit: trains AUV-Net on a dataset with a preset's multi-stage schedule, into a run folder.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <limits>
#include <memory>
#include <thread>

#include "auvnet/learn/cpu_allocator.h"
#include "auvnet/learn/error.h"
#include "auvnet/learn/io/fit.h"
#include "device_option.h"
#include "progress_bar.h"
#include "cli_errors.h"

namespace learn = auvnet::learn;

namespace {

std::atomic<bool> stop_requested{false};

extern "C" void request_stop(int) { stop_requested = true; }

std::string epoch_line(const learn::EpochReport& r, int epochs) {
  char line[256];
  std::snprintf(line, sizeof line,
                "epoch %4d/%d  stage %d  color %.5f  normal %.5f  xyz %.5f  smooth %.6f  prior %.5f  fold %.4f  total %.5f  %.1f s",
                r.epoch + 1, epochs, r.stage + 1, r.color, r.normal, r.xyz, r.smooth, r.prior, r.fold, r.total, r.seconds);
  if (r.sync_seconds > 0) return line + ("  (all-reduce " + std::to_string(static_cast<int>(100 * r.sync_seconds / r.seconds + 0.5)) + " %)");
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Trains AUV-Net (aligned UV maps) on a dataset made by auv-preprocess, with a preset's "
               "multi-stage schedule. Writes checkpoints, a loss log and preview images into the run folder."};
  const CLI::Range positive(1, std::numeric_limits<int>::max());  // counts that 0 or less would make wrong
  learn::FitOptions options;
  std::string device = "cpu";
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  app.add_option("--dataset", options.dataset, "Dataset folder (auv-preprocess --output)");
  app.add_option("--preset", options.preset, "Preset name (data/configs/NAME.toml) or .toml path");
  app.add_option("--out", options.run, "Run folder")->required();
  app.add_option("--epochs-scale", options.epochs_scale, "Multiply every stage's epochs by this")->capture_default_str();
  app.add_option("--min-prior-steps", options.min_prior_steps,
                 "At least this many steps of the prior however short the schedule (default: the preset's)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--threads", threads, "CPU threads for LibTorch")->capture_default_str()->check(positive);
  app.add_option("--device", device, "cpu, cuda or cuda:N")->capture_default_str();
  app.add_option("--seed", options.seed, "Seed of the initial weights and of every random choice")->capture_default_str();
  app.add_flag("--resume", options.resume, "Continue the run in --out where it stopped");
  app.add_option("--shapes-per-step", options.shapes_per_step,
                 "Shapes whose mean gradient makes one Adam step (per rank; the paper: 1)")
      ->capture_default_str()->check(positive);
  // Data-parallel training: torchrun's environment (MASTER_ADDR, MASTER_PORT, WORLD_SIZE, RANK),
  // or these flags for schedulers that pass flags; the flags win.
  int world_size = 0, rank = -1;
  std::string master;
  app.add_option("--world-size", world_size, "Processes training together (data-parallel; default: WORLD_SIZE or 1)")
      ->check(positive);
  app.add_option("--rank", rank, "This process's rank, 0 to world size - 1 (default: RANK)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--master", master, "host:port of rank 0 (default: MASTER_ADDR:MASTER_PORT)");
  CLI11_PARSE(app, argc, argv);

  auvnet::apps::messages_to_stderr();
  return auvnet::apps::run_reporting_errors([&] {
    if (!options.resume && (options.dataset.empty() || options.preset.empty())) {
      throw learn::LearnError("a new run needs --dataset and --preset (or --resume an existing one)");
    }
    options.group = learn::process_group_from_environment();
    if (world_size > 0 || rank >= 0 || !master.empty()) {
      if (!options.group) options.group = learn::ProcessGroupOptions{};
      if (world_size > 0) options.group->world_size = world_size;
      if (rank >= 0) options.group->rank = rank;
      if (!master.empty()) learn::parse_master(master, *options.group);
    }
    torch::set_num_threads(threads);  // Debian's LibTorch starts with one thread
    options.device = auvnet::apps::parse_device(device);
    // The training steps reuse their large CPU buffers instead of faulting fresh pages in each time.
    if (options.device.is_cpu()) learn::use_caching_cpu_allocator();
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);

    std::unique_ptr<auvnet::apps::ProgressBar> bar;
    learn::FitCallbacks callbacks;
    callbacks.message = [](const std::string& text) { std::printf("%s\n", text.c_str()); };
    callbacks.should_stop = [] { return stop_requested.load(); };
    int total_epochs = 0;
    callbacks.on_step = [&](int epoch, int epochs, int step, int steps) {
      if (!bar) bar = std::make_unique<auvnet::apps::ProgressBar>(static_cast<size_t>(epochs) * steps,
                                                                  static_cast<size_t>(epoch) * steps + step - 1);
      total_epochs = epochs;
      bar->advance("epoch " + std::to_string(epoch + 1) + "/" + std::to_string(epochs));
    };
    callbacks.on_epoch = [&](const learn::EpochReport& r) {
      const std::string line = epoch_line(r, total_epochs);
      if (bar) bar->print(line); else std::printf("%s\n", line.c_str());
    };
    const learn::FitResult result = learn::fit(options, callbacks);
    if (bar) bar->finish();
    if (result == learn::FitResult::stopped) {
      std::printf("stopped; checkpoint written. Continue with: auv-fit --out %s --resume\n", options.run.c_str());
      return 130;
    }
    std::printf("done: %s\n", options.run.c_str());
    return 0;
  });
}
