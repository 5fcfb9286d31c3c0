// auv-align2d: the 2D texture alignment experiment of the paper's Sec. 3.1 on a folder of face
// photographs: warps them, trains the alignment module, reports the alignment error E next to the
// identity map's E_0, and writes the Fig. 2 style figure and every photograph's aligned texture.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>

#include "auvnet/learn/io/align2d_experiment.h"
#include "progress_bar.h"
#include "cli_errors.h"

namespace align2d = auvnet::learn::align2d;

int main(int argc, char** argv) {
  CLI::App app{"The 2D texture alignment experiment (AUV-Net Sec. 3.1): face photographs warped by random "
               "perspective maps are aligned by a basis generator, a UV mapper and a CNN encoder. Writes "
               "figure.png, summary.json and aligned/ (every photograph's aligned texture, the figure's row (e), "
               "as a gray PNG named after it: s1/1.pgm -> aligned/s1-1.png) into --out."};
  align2d::ExperimentOptions o;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::uint64_t seed = 0;
  app.add_option("--faces", o.faces, "Folder of s<k>/<n>.pgm photographs (the ORL faces)")->required();
  app.add_option("--out", o.out, "Output folder")->required();
  app.add_option("--limit", o.data.limit, "Use only the first N photographs (0: all)")->capture_default_str();
  app.add_option("--jitter", o.data.jitter, "Corner jitter of the warps, fraction of the side")->capture_default_str();
  app.add_option("--face-height", o.data.face_height, "Photograph height on the canvas, fraction of the side")
      ->capture_default_str();
  app.add_option("--bases", o.net.generator.bases, "Basis images N")->capture_default_str();
  app.add_option("--generator-width", o.net.generator.width, "Hidden width of the basis generator")
      ->capture_default_str();
  app.add_option("--uv-width", o.net.uv_mapper_width, "Hidden width of the UV mapper")->capture_default_str();
  app.add_option("--octaves", o.net.octaves, "Frequency bands of uv for the basis generator (0: uv alone)")
      ->capture_default_str();
  app.add_option("--band-epochs", o.train.band_epochs,
                 "Epochs after the prior ones over which the bands open one by one (0: all at once)")
      ->capture_default_str();
  app.add_option("--code", o.net.encoder.shape_code, "Shape code size")->capture_default_str();
  app.add_option("--epochs", o.train.epochs, "Epochs")->capture_default_str();
  app.add_option("--prior-epochs", o.train.prior_epochs, "Epochs with the prior loss uv = point")->capture_default_str();
  app.add_option("--images-per-step", o.train.images_per_step, "Images per step")->capture_default_str();
  app.add_option("--pixels", o.train.pixels_per_image, "Random pixels per image per step")->capture_default_str();
  app.add_option("--lr", o.train.learning_rate, "Adam learning rate")->capture_default_str();
  app.add_flag("--cosine", o.train.cosine_decay,
               "Let the learning rate fall along a half cosine to 0 over --epochs (set --epochs to what fits "
               "--minutes)");
  app.add_option("--error-every", o.error_every, "Epochs between measurements of E")->capture_default_str();
  app.add_option("--columns", o.figure_columns, "Images shown in the figure")->capture_default_str();
  app.add_option("--minutes", o.minutes,
                 "Time budget: no epoch is started that would end past it (judged by the last one; 0: none)")
      ->capture_default_str();
  app.add_option("--threads", threads, "CPU threads for LibTorch")->capture_default_str();
  app.add_option("--seed", seed, "Seed of the warps, the initial weights and every random choice")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  o.data.seed = seed;
  o.train.seed = seed;

  auvnet::apps::messages_to_stderr();
  return auvnet::apps::run_reporting_errors([&] {
    torch::set_num_threads(threads);  // Debian's LibTorch starts with one thread
    std::unique_ptr<auvnet::apps::ProgressBar> bar;
    align2d::ExperimentCallbacks callbacks;
    callbacks.message = [](const std::string& text) { std::printf("%s\n", text.c_str()); };
    callbacks.on_step = [&](int epoch, int epochs, int step, int steps) {
      if (!bar) bar = std::make_unique<auvnet::apps::ProgressBar>(static_cast<size_t>(epochs) * steps);
      bar->advance("epoch " + std::to_string(epoch + 1) + "/" + std::to_string(epochs) + " step " +
                   std::to_string(step) + "/" + std::to_string(steps));
    };
    callbacks.on_epoch = [&](const align2d::EpochReport& r, double error) {
      char measured[32] = "";
      if (error >= 0) std::snprintf(measured, sizeof measured, "E %.4f  ", error);
      char line[256];
      std::snprintf(line, sizeof line, "epoch %3d/%d  %s  lr %.1e  bands %.1f  mse %.5f (%.2f dB)  prior %.5f  %s%.1f s",
                    r.epoch + 1, o.train.epochs, r.prior ? "prior" : "recon", r.learning_rate, r.band_progress, r.mse,
                    10 * std::log10(1 / std::max(r.mse, 1e-12)), r.prior_mse, measured, r.seconds);
      if (bar) bar->print(line); else std::printf("%s\n", line);
    };
    const align2d::ExperimentResult r = align2d::run_experiment(o, callbacks);
    if (bar) bar->finish();
    std::printf("alignment error E %.4f  identity map E0 %.4f  (E0 / E = %.2f)\n", r.error, r.baseline,
                r.baseline / r.error);
    std::printf("reconstruction PSNR %.2f dB  wall time %.0f s  %d images  %d epochs\n", r.psnr, r.seconds, r.images,
                r.epochs);
    std::printf("wrote %s, %s and %zu aligned textures in %s\n", r.figure.c_str(), r.summary.c_str(),
                r.aligned_files.size(), r.aligned.c_str());
    return 0;
  });
}
