// auv-eval: one-shot part segmentation (learned map vs nearest-neighbour and prior-only
// baselines) and UV quality of a run's aligned meshes, as Markdown tables and a JSON report.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "auvnet/eval/eval_run.h"
#include "auvnet/geometry/atomic_file.h"
#include "auvnet/texture/results_page.h"
#include "progress_bar.h"
#include "cli_errors.h"

namespace eval = auvnet::eval;

int main(int argc, char** argv) {
  CLI::App app{"Evaluates a run: one-shot part segmentation IoU (learned, learned-uv, learned-box, prior-only, "
               "nearest neighbour, nearest in the unit box) over "
               "exemplars, and the distortion, overlap and texel utilisation of its aligned UV maps."};
  eval::EvalOptions options;
  std::filesystem::path json_out, markdown_out;
  app.add_option("--run", options.run, "Run folder (auv-fit --out); chart frames are fitted into it if absent")->required();
  app.add_option("--dataset", options.dataset, "Dataset folder; default: the run's");
  app.add_option("--labels-dir", options.labels_dir, "Label files LABELS_DIR/NAME.json; default: --labels-name beside "
                                                     "each shape's source mesh");
  app.add_option("--labels-name", options.labels_name, "Label file name beside each source mesh")->capture_default_str();
  app.add_option("--exemplars", options.exemplars, "Exemplar shapes (names); default: --exemplar-count drawn with --seed")
      ->delimiter(',');
  app.add_option("--exemplar-count", options.exemplar_count, "How many exemplars to draw")->capture_default_str();
  app.add_option("--shapes", options.shapes, "Only these shapes (names)")->delimiter(',');
  app.add_option("--points", options.shape.points, "Evaluated points per shape")->capture_default_str();
  app.add_option("--seed", options.shape.seed, "Seed of the point and exemplar draws")->capture_default_str();
  app.add_option("--label-size", options.shape.label_size, "Chart and label images are SIZE x SIZE")->capture_default_str();
  app.add_option("--overlap-resolution", options.shape.overlap_resolution, "Texels per side for the overlap measure")
      ->capture_default_str();
  app.add_option("--overlap-distance", options.shape.overlap_distance, "Points farther apart than this share no texel")
      ->capture_default_str();
  app.add_option("--threads", options.threads, "CPU threads for LibTorch")->capture_default_str();
  bool raw_uv = false;
  app.add_flag("--raw-uv", raw_uv, "Measure the raw learned UVs, as auv-export --raw-uv writes them (default: the "
                                   "fold-free charts auv-export writes)");
  app.add_option("--images", options.images, "Write each exemplar's label images (PNG) into this folder, and for "
                                             "each exemplar and diagnosed shape a sheet of where each method is right");
  app.add_option("--diagnose", options.diagnose, "Shapes (names) to diagnose with --images; default: the first "
                                                 "--diagnose-count shapes that are no exemplar")->delimiter(',');
  app.add_option("--diagnose-count", options.diagnose_count, "How many shapes to diagnose by default")->capture_default_str();
  app.add_option("--json", json_out, "Write the full report here");
  app.add_option("--markdown", markdown_out, "Write the tables here (they are printed as well)");
  CLI11_PARSE(app, argc, argv);
  options.shape.fold_free = !raw_uv;

  auvnet::apps::messages_to_stderr();
  return auvnet::apps::run_reporting_errors([&] {
    std::unique_ptr<auvnet::apps::ProgressBar> bar;
    eval::EvalCallbacks callbacks;
    callbacks.message = [&](const std::string& text) {
      if (bar) bar->print(text); else std::printf("%s\n", text.c_str());
    };
    callbacks.on_shape = [&](const std::string& name, size_t done, size_t total) {
      if (!bar) bar = std::make_unique<auvnet::apps::ProgressBar>(total, done - 1);
      bar->advance(name);
    };
    const eval::EvalReport report = eval::evaluate_run(options, callbacks);
    if (bar) bar->finish();
    for (const auto& shape : report.shapes) {
      if (shape.matched_faces >= 0 && shape.matched_faces < shape.faces) {
        std::printf("%s: %ld of %ld faces matched their source face's label\n", shape.name.c_str(), shape.matched_faces,
                    shape.faces);
      }
    }
    const std::string markdown = eval::report_markdown(report);
    std::printf("\n%s", markdown.c_str());
    if (!json_out.empty()) eval::write_report_json(json_out, report);
    if (!markdown_out.empty()) auvnet::geometry::write_text_atomically(markdown_out, markdown);
    if (!options.images.empty()) {
      // The label images and diagnosis sheets, by name, on a page beside them.
      auvnet::texture::ResultsPage page;
      page.title = "auv-eval: label images and diagnoses";
      for (const auto& entry : std::filesystem::directory_iterator(options.images)) {
        if (entry.path().extension() == ".png") page.images.push_back({entry.path().stem().string(), entry.path()});
      }
      std::sort(page.images.begin(), page.images.end(), [](const auto& a, const auto& b) { return a.file < b.file; });
      auvnet::texture::write_results_page(options.images / "index.html", page);
      std::printf("images: %s\n", (options.images / "index.html").c_str());
    }
    // As auv-preprocess: the others are scored, and the status says that not every shape was.
    if (!report.failed.empty()) {
      std::fprintf(stderr, "%zu shapes could not be evaluated (listed above and in the report)\n", report.failed.size());
      return 1;
    }
    return 0;
  });
}
