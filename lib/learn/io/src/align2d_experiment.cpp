#include "auvnet/learn/io/align2d_experiment.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "auvnet/common/stopwatch.h"
#include "auvnet/learn/align2d/alignment_error.h"
#include "auvnet/learn/error.h"
#include "auvnet/learn/io/align2d_figure.h"
#include "text_file.h"

namespace fs = std::filesystem;

namespace auvnet::learn::align2d {

namespace {

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char line[256];
  std::snprintf(line, sizeof line, pattern, a, b, c);
  return line;
}

nlohmann::json describe(const ExperimentOptions& o, const ExperimentResult& r) {
  return {{"images", r.images},
          {"epochs_trained", r.epochs},
          {"minutes_budget", o.minutes},
          {"alignment_error", r.error},
          {"identity_alignment_error", r.baseline},
          {"psnr_db", r.psnr},
          {"seconds", r.seconds},
          {"aligned_textures", {{"folder", "aligned"}, {"count", r.aligned_files.size()}}},
          {"faces", o.faces.string()},
          {"data", {{"side", o.data.side}, {"face_height", o.data.face_height}, {"jitter", o.data.jitter},
                    {"grid", o.data.grid}, {"inset", o.data.inset}, {"seed", o.data.seed}}},
          {"net", {{"bases", o.net.generator.bases}, {"generator_width", o.net.generator.width},
                   {"uv_mapper_width", o.net.uv_mapper_width}, {"uv_mapper_layers", o.net.uv_mapper_layers},
                   {"octaves", o.net.octaves},
                   {"shape_code", o.net.encoder.shape_code}, {"encoder_features", o.net.encoder.features}}},
          {"train", {{"epochs", o.train.epochs}, {"prior_epochs", o.train.prior_epochs},
                     {"prior_weight", o.train.prior_weight}, {"images_per_step", o.train.images_per_step},
                     {"pixels_per_image", o.train.pixels_per_image}, {"learning_rate", o.train.learning_rate},
                     {"band_epochs", o.train.band_epochs},
                     {"cosine_decay", o.train.cosine_decay},
                     {"seed", o.train.seed}}}};
}

}  // namespace

ExperimentResult run_experiment(const ExperimentOptions& options, const ExperimentCallbacks& callbacks) {
  const auto say = [&](const std::string& text) {
    if (callbacks.message) callbacks.message(text);
  };
  if (options.error_every < 1 || options.psnr_pixels < 1 || options.figure_columns < 1 || !(options.minutes >= 0)) {
    throw LearnError("align2d: --error-every, the PSNR pixels and the figure columns must be at least 1, the "
                     "minutes at least 0");
  }
  Stopwatch clock;
  AlignNetOptions net = options.net;
  net.encoder.image_size = options.data.side;
  say("loading " + options.faces.string());
  const FaceSet faces = load_faces(options.faces, options.data);
  ExperimentResult result;
  result.images = static_cast<int>(faces.names.size());
  if (result.images < 2) throw LearnError(options.faces.string() + ": the alignment needs at least 2 photographs");
  result.baseline = alignment_error(faces.warped_canonical);
  say(format("%.0f images on a %.0f^2 canvas; identity map (no alignment): E0 %.4f", result.images, options.data.side,
             result.baseline));

  Trainer trainer(net, options.train, faces.images);
  double last_epoch = 0;
  while (!trainer.finished()) {
    if (options.minutes > 0 && clock.elapsed() + last_epoch > 60 * options.minutes) {
      say(format("stopping after %.0f epochs: another would pass the budget of %.1f minutes", trainer.epoch(),
                 options.minutes));
      break;
    }
    const int epoch = trainer.epoch();
    const EpochReport report = trainer.train_epoch([&](int step, int steps) {
      if (callbacks.on_step) callbacks.on_step(epoch, options.train.epochs, step, steps);
    });
    last_epoch = report.seconds;
    double error = -1;
    if ((epoch + 1) % options.error_every == 0 || trainer.finished()) {
      error = alignment_error(map_points(trainer.model(), faces.images, faces.warped_canonical));
    }
    if (callbacks.on_epoch) callbacks.on_epoch(report, error);
  }
  result.epochs = trainer.epoch();
  // Measured again here (cheap) because the budget may stop training between two measurements.
  result.error = alignment_error(map_points(trainer.model(), faces.images, faces.warped_canonical));

  say("measuring the reconstruction PSNR, drawing the figure and the aligned textures");
  result.psnr = reconstruction_psnr(trainer.model(), faces.images, options.psnr_pixels, options.train.seed);
  std::vector<int64_t> shown;
  const int columns = std::min(options.figure_columns, result.images);
  for (int k = 0; k < columns; ++k) shown.push_back(static_cast<int64_t>(k) * result.images / columns);
  fs::create_directories(options.out);
  result.figure = options.out / "figure.png";
  write_figure(trainer.model(), faces, shown, result.figure);
  result.aligned = options.out / "aligned";
  result.aligned_files = write_aligned_textures(trainer.model(), faces, fit_window(trainer.model(), faces), result.aligned);
  result.seconds = clock.elapsed();
  result.summary = options.out / "summary.json";
  write_text(result.summary, describe(options, result).dump(2) + "\n");
  return result;
}

}  // namespace auvnet::learn::align2d
