// auv-svr: textured single-view reconstruction (paper Sec. 4.4). `render`: every shape of a
// dataset seen from a ring of cameras, the images the network trains on, with the cameras that made
// them (VIEWS/NAME/view_NN.png, VIEWS/cameras.json). `train`: the SVR network against a trained
// run's codes, chart images and shapes. `predict`: one image -> a textured mesh. `eval`: the
// predictions for held-out shapes against their true views, beside a nearest-texture baseline.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/svr/reconstruct.h"
#include "auvnet/svr/svr_eval.h"
#include "auvnet/svr/svr_model.h"
#include "auvnet/svr/training_set.h"
#include "auvnet/texture/camera.h"
#include "auvnet/texture/training_views.h"
#include "cli_errors.h"
#include "device_option.h"
#include "progress_bar.h"

namespace svr = auvnet::svr;
namespace texture = auvnet::texture;

namespace {

struct TrainCommand {
  svr::TrainingSetOptions set;
  svr::SvrTrainOptions training;
  std::string preset = "cpu", device = "cpu";
  std::filesystem::path out;
};

int train(TrainCommand& c) {
  svr::SvrLayout layout = svr::svr_preset(c.preset);
  c.training.device = auvnet::apps::parse_device(c.device);
  // A model file that cannot be written is found out now, not after the training.
  if (!c.out.parent_path().empty() && !std::filesystem::is_directory(c.out.parent_path())) {
    throw std::runtime_error(c.out.string() + ": its folder does not exist");
  }
  c.set.image_size = layout.image_size;
  c.set.chart_size = layout.chart_size;
  std::printf("reading the training set (views %s, chart images %s, codes of %s)\n", c.set.views.c_str(),
              c.set.exports.c_str(), c.set.run.c_str());
  const svr::SvrTrainingSet set = svr::read_training_set(c.set, [](const std::string& line) {
    std::printf("  %s\n", line.c_str());
  });
  std::printf("training on %zu shapes x %d views, %d epochs, preset %s\n", set.names.size(), set.views,
              c.training.epochs, c.preset.c_str());
  const svr::SvrModel model = svr::SvrModel::train(set, layout, c.training, [](const svr::SvrEpochReport& r) {
    std::printf("epoch %d/%d  code %.5f  texture %.5f  occupancy %.5f  %.1f s\n", r.epoch, r.epochs, r.code_loss,
                r.texture_loss, r.occupancy_loss, r.seconds);
  });
  model.save(c.out);
  std::printf("wrote %s\n", c.out.c_str());
  return 0;
}

int predict(const svr::ReconstructOptions& options) {
  const svr::ReconstructReport r = svr::reconstruct(options, [](const std::string& line) {
    std::fprintf(stderr, "%s\n", line.c_str());
  });
  std::printf("%s: %ld vertices, %ld faces  predict %.2f s  mesh %.2f s  map %.2f s  write %.2f s\n",
              options.out.c_str(), r.vertices, r.faces, r.predict_seconds, r.mesh_seconds, r.map_seconds,
              r.write_seconds);
  return 0;
}

struct EvalCommand {
  svr::SvrEvalOptions options;
  std::filesystem::path out;
  int cell = 160;
};

int evaluate(const EvalCommand& c) {
  const std::vector<svr::SvrCase> cases = svr::evaluate_svr(c.options, [](const std::string& line) {
    std::printf("%s\n", line.c_str());
  });
  const std::string table = svr::svr_markdown(cases);
  std::filesystem::create_directories(c.out);
  auvnet::geometry::write_text_atomically(c.out / "svr.md", table);
  std::vector<unsigned char> png;
  cv::imencode(".png", svr::svr_sheet(cases, c.cell), png);
  auvnet::geometry::write_text_atomically(c.out / "svr_sheet.png", std::string(png.begin(), png.end()));
  std::printf("%s\nwrote %s and %s\n", table.c_str(), (c.out / "svr.md").c_str(), (c.out / "svr_sheet.png").c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Textured single-view reconstruction: a textured mesh from one image, by a network trained on a run's "
               "shapes seen through known cameras."};
  app.require_subcommand(1);
  CLI::App* render = app.add_subcommand("render", "Render every shape of a dataset from a ring of cameras around it: "
                                                  "VIEWS/NAME/view_NN.png (RGBA) and VIEWS/cameras.json");
  texture::TrainingViewOptions options;
  int size = 128, azimuths = 12;
  std::vector<double> elevations = {15, 35};
  double distance = 2.2, fov = 40;
  render->add_option("--dataset", options.dataset, "Dataset folder (auv-preprocess --output)")->required();
  render->add_option("--out", options.out, "Output folder VIEWS: one sub-folder per shape, and cameras.json")
      ->required();
  render->add_option("--size", size, "Views are SIZE x SIZE pixels")->capture_default_str();
  render->add_option("--azimuths", azimuths, "Cameras per elevation, evenly spaced; azimuth 0 sees the front (+x)")
      ->capture_default_str();
  render->add_option("--elevations", elevations, "Degrees above the horizon, one ring of cameras each")
      ->capture_default_str()->delimiter(',');
  render->add_option("--distance", distance, "Distance of the cameras from the origin (the shapes lie in the unit "
                                             "cube around it)")->capture_default_str();
  render->add_option("--fov", fov, "Field of view in degrees")->capture_default_str();
  render->add_option("--shapes", options.shapes, "Only these shapes (names)")->delimiter(',');

  CLI::App* train_command = app.add_subcommand("train", "Train the SVR network on a run's shapes: their views "
                                                         "(auv-svr render), chart images (auv-export) and codes");
  TrainCommand t;
  train_command->add_option("--run", t.set.run, "The trained run (auv-fit --out)")->required();
  train_command->add_option("--views", t.set.views, "Views of the run's shapes (auv-svr render --out)")->required();
  train_command->add_option("--exports", t.set.exports, "The run's exported shapes (auv-export --out)")->required();
  train_command->add_option("--out", t.out, "The model file to write")->required();
  train_command->add_option("--preset", t.preset, "Network sizes: cpu (small, 64 px charts) or paper (ResNet-18's "
                                                  "widths, 512 px charts)")->capture_default_str();
  train_command->add_option("--epochs", t.training.epochs, "Passes over every (shape, view) pair")->capture_default_str();
  train_command->add_option("--batch", t.training.batch, "Views per step")->capture_default_str();
  train_command->add_option("--learning-rate", t.training.learning_rate,
                            "Adam's step for the image encoder and texture decoder")->capture_default_str();
  train_command->add_option("--implicit-learning-rate", t.training.implicit_learning_rate,
                            "Adam's step for the implicit (occupancy) decoder")->capture_default_str();
  train_command->add_option("--implicit-steps", t.training.implicit_steps,
                            "Steps of the implicit decoder per step of the image networks")->capture_default_str();
  train_command->add_option("--points", t.training.points, "Occupancy samples per shape and implicit step")
      ->capture_default_str();
  train_command->add_option("--seed", t.training.seed, "Weights, batches and samples")->capture_default_str();
  train_command->add_option("--shapes", t.set.shapes, "Only these shapes (default: all of the run's dataset)")
      ->delimiter(',');
  train_command->add_option("--exclude", t.set.exclude, "Hold these shapes out (to measure on them)")->delimiter(',');
  train_command->add_option("--threads", t.set.threads, "LibTorch threads (0: LibTorch's default)")->capture_default_str();
  train_command->add_option("--device", t.device, "cpu, cuda or cuda:N")->capture_default_str();

  CLI::App* predict_command = app.add_subcommand("predict", "One image -> a textured mesh: the predicted shape (or "
                                                            "--mesh) with the predicted aligned texture, written like "
                                                            "auv-export (OBJ, atlas, GLB)");
  svr::ReconstructOptions p;
  std::string up, front;
  bool raw_uv = false;
  predict_command->add_option("--run", p.run, "The run the model was trained on")->required();
  predict_command->add_option("--model", p.model, "The SVR model (auv-svr train --out)")->required();
  predict_command->add_option("--image", p.image, "The input image (PNG, JPEG ...; grey or colour, with or without "
                                                  "alpha, any size: laid over white and made square)")->required();
  predict_command->add_option("--out", p.out, "Output folder of the textured mesh (replaced whole)")->required();
  predict_command->add_option("--mesh", p.mesh, "Put the predicted texture on this mesh instead of the predicted shape");
  predict_command->add_option("--up", up, "With --mesh: its up axis, e.g. z (default: the run dataset's source axes)");
  predict_command->add_option("--front", front, "With --mesh: its front axis, e.g. y (default: the run dataset's)");
  predict_command->add_option("--resolution", p.resolution, "Occupancy grid of the predicted shape")
      ->capture_default_str();
  predict_command->add_flag("--raw-uv", raw_uv, "Keep the raw learned UVs (no untangling of the charts)");
  predict_command->add_option("--threads", p.threads, "LibTorch threads (0: LibTorch's default)")->capture_default_str();

  CLI::App* eval_command = app.add_subcommand("eval", "Measure the model on shapes it was not trained on: SSIM, "
                                                      "feature-L1 and silhouette IoU of the prediction rendered through "
                                                      "every camera, Chamfer distance, beside a nearest-texture baseline");
  EvalCommand e;
  eval_command->add_option("--run", e.options.run, "The run the model was trained on")->required();
  eval_command->add_option("--model", e.options.model, "The SVR model (auv-svr train --out)")->required();
  eval_command->add_option("--views", e.options.views, "Views of the run's shapes (auv-svr render --out)")->required();
  eval_command->add_option("--exports", e.options.exports, "The run's exported shapes (the baseline's textures)")
      ->required();
  eval_command->add_option("--out", e.out, "Folder for svr.md (the figures) and svr_sheet.png")->required();
  eval_command->add_option("--shapes", e.options.shapes, "Measure these (default: the run's shapes the model was not "
                                                         "trained on)")->delimiter(',');
  eval_command->add_option("--inputs", e.options.inputs, "The cameras whose views are the inputs")
      ->capture_default_str()->delimiter(',');
  eval_command->add_option("--resolution", e.options.resolution, "Occupancy grid of the predicted shape")
      ->capture_default_str();
  eval_command->add_option("--chamfer-points", e.options.chamfer_points, "Points sampled on each surface")
      ->capture_default_str();
  eval_command->add_option("--seed", e.options.seed, "The surface samples")->capture_default_str();
  eval_command->add_option("--cell", e.cell, "Pixels per image in the sheet")->capture_default_str();
  eval_command->add_option("--threads", e.options.threads, "LibTorch threads (0: LibTorch's default)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  auvnet::apps::messages_to_stderr();
  if (train_command->parsed()) return auvnet::apps::run_reporting_errors([&] { return train(t); });
  if (eval_command->parsed()) return auvnet::apps::run_reporting_errors([&] { return evaluate(e); });
  if (predict_command->parsed()) {
    return auvnet::apps::run_reporting_errors([&] {
      if (up.empty() != front.empty()) throw std::runtime_error("give both --up and --front, or neither");
      if (!up.empty() && p.mesh.empty()) throw std::runtime_error("--up/--front: only with --mesh");
      if (!up.empty()) p.source = auvnet::geometry::make_frame(up, front);
      p.texture.fold_free = !raw_uv;
      return predict(p);
    });
  }
  return auvnet::apps::run_reporting_errors([&] {
    options.cameras = texture::view_ring(azimuths, elevations, distance, fov, size);
    std::unique_ptr<auvnet::apps::ProgressBar> bar;
    texture::TrainingViewCallbacks callbacks;
    callbacks.message = [&](const std::string& text) {
      if (bar) bar->print(text); else std::printf("%s\n", text.c_str());
    };
    callbacks.on_shape = [&](const texture::RenderedShapeReport& r, size_t done, size_t total) {
      if (!bar) bar = std::make_unique<auvnet::apps::ProgressBar>(total, done - 1);
      if (!r.failure.empty()) {
        bar->print_problem("error: " + r.name + ": not rendered: " + r.failure);
      } else {
        char line[256];
        std::snprintf(line, sizeof line,
                      "%zu/%zu %-12s %7ld faces  %zu views  load %.2f s  render %.2f s  write %.2f s", done, total,
                      r.name.c_str(), r.faces, options.cameras.size(), r.load_seconds, r.render_seconds,
                      r.write_seconds);
        bar->print(line);
      }
      bar->advance(r.name);
    };
    const auto reports = texture::write_training_views(options, callbacks);
    if (bar) bar->finish();
    const auto failed = std::count_if(reports.begin(), reports.end(), [](const auto& r) { return !r.failure.empty(); });
    std::printf("rendered %zu shapes, %zu views each, into %s (cameras in %s)\n",
                reports.size() - static_cast<size_t>(failed), options.cameras.size(), options.out.c_str(),
                (options.out / "cameras.json").c_str());
    if (failed > 0) std::fprintf(stderr, "%zu shapes not rendered (see above)\n", static_cast<size_t>(failed));
    return failed > 0 ? 1 : 0;
  });
}
