// auv-svr: textured single-view reconstruction (issue 22). `render`: every shape of a dataset seen
// from a ring of cameras, the images the network trains on, with the cameras that made them
// (VIEWS/NAME/view_NN.png, VIEWS/cameras.json).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "auvnet/texture/camera.h"
#include "auvnet/texture/training_views.h"
#include "cli_errors.h"
#include "progress_bar.h"

namespace texture = auvnet::texture;

int main(int argc, char** argv) {
  CLI::App app{"Textured single-view reconstruction: the training views of a dataset's shapes, rendered through "
               "known cameras."};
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
  CLI11_PARSE(app, argc, argv);

  auvnet::apps::messages_to_stderr();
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
