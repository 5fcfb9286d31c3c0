// auv-export: a run's aligned UVs and textures for every shape of a dataset, as OBJ/MTL + PNG per
// chart, an atlas OBJ and a GLB per shape; OUT/index.html shows them in a browser.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>
#include <thread>

#include "auvnet/texture/export_run.h"
#include "auvnet/texture/results_page.h"
#include "progress_bar.h"
#include "cli_errors.h"

namespace texture = auvnet::texture;

int main(int argc, char** argv) {
  CLI::App app{"Exports a run's aligned UV maps: per shape, the original mesh with the learned UVs, one aligned "
               "texture image per chart (inpainted), an atlas OBJ and a GLB."};
  const CLI::Range positive(1, std::numeric_limits<int>::max());  // counts that 0 or less would make wrong
  texture::ExportOptions options;
  options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string frame = "normalised";
  app.add_option("--run", options.run, "Run folder (auv-fit --out)")->required();
  app.add_option("--dataset", options.dataset, "Dataset folder; default: the run's");
  app.add_option("--out", options.out, "Output folder (one sub-folder per shape)")->required();
  app.add_option("--shapes", options.shapes, "Only these shapes (names)")->delimiter(',');
  app.add_option("--size", options.texture.size, "Chart images are SIZE x SIZE")
      ->capture_default_str()->check(CLI::Range(1, texture::kMaxTextureSize));
  app.add_option("--frame", frame, "Coordinates of the written meshes: normalised (the dataset's) or source "
                                   "(the input files')")->capture_default_str()->check(CLI::IsMember({"normalised", "source"}));
  app.add_option("--threads", options.threads, "CPU threads for LibTorch")->capture_default_str()->check(positive);
  bool raw_uv = false;
  app.add_flag("--raw-uv", raw_uv, "Keep the raw learned UVs: no untangling of the charts (flipped and "
                                   "overlapping UV triangles stay as the UV mapper gives them)");
  CLI11_PARSE(app, argc, argv);
  options.frame = frame == "source" ? texture::ExportFrame::source : texture::ExportFrame::normalised;
  options.texture.fold_free = !raw_uv;

  auvnet::apps::messages_to_stderr();
  return auvnet::apps::run_reporting_errors([&] {
    std::unique_ptr<auvnet::apps::ProgressBar> bar;
    texture::ExportCallbacks callbacks;
    callbacks.message = [&](const std::string& text) {
      if (bar) bar->print(text); else std::printf("%s\n", text.c_str());
    };
    callbacks.on_shape = [&](const texture::ExportedShapeReport& r, size_t done, size_t total) {
      if (!bar) bar = std::make_unique<auvnet::apps::ProgressBar>(total, done - 1);
      if (!r.failure.empty()) {
        bar->print_problem("error: " + r.name + ": not exported: " + r.failure);
        bar->advance(r.name);
        return;
      }
      char line[320];
      std::snprintf(line, sizeof line,
                    "%zu/%zu %-12s %7ld faces %7ld uvs  load %.2f s  map+texture %.2f s (fold-free %.2f s, folded "
                    "faces %ld -> %ld)  write %.2f s",
                    done, total, r.name.c_str(), r.faces, r.texture_coordinates, r.load_seconds, r.map_seconds,
                    r.fold_free_seconds, r.bad_faces_before, r.bad_faces_after, r.write_seconds);
      bar->print(line);
      bar->advance(r.name);
    };
    const auto reports = texture::export_run(options, callbacks);
    if (bar) bar->finish();
    // The page shows every shape in the folder, those of earlier exports into it too.
    texture::write_results_page(options.out / "index.html", texture::export_page(options.out));
    const auto failed = std::count_if(reports.begin(), reports.end(), [](const auto& r) { return !r.failure.empty(); });
    std::printf("exported %zu shapes into %s (open %s in a browser)\n", reports.size() - static_cast<size_t>(failed),
                options.out.c_str(), (options.out / "index.html").c_str());
    if (failed > 0) std::fprintf(stderr, "%zu shapes not exported (see above)\n", static_cast<size_t>(failed));
    return failed > 0 ? 1 : 0;
  });
}
