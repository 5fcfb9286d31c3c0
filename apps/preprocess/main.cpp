// auv-preprocess: a folder (or list) of textured meshes -> an AUV-Net dataset.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <limits>
#include <thread>

#include "auvnet/common/stopwatch.h"
#include "auvnet/geometry/dataset_preset.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/preprocess_batch.h"
#include "progress_bar.h"
#include "cli_errors.h"

namespace geo = auvnet::geometry;

namespace {

struct Arguments {
  std::string input, output, preset, up, front, shard = "0/1", prior, texture;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  geo::PreprocessSettings settings;
};

// The settings from the preset, then the command line on top.
geo::PreprocessSettings resolve_settings(const Arguments& args) {
  geo::PreprocessSettings settings = args.settings;
  if (!args.preset.empty()) {
    const geo::DatasetPreset preset = geo::load_dataset_preset(args.preset);
    settings.target = preset.target;
    settings.source = preset.source.value_or(preset.target);
    settings.prior = preset.prior;
  } else {
    settings.source = settings.target;
  }
  if (args.up.empty() != args.front.empty()) throw geo::GeometryError("give both --up and --front, or neither");
  if (!args.up.empty()) settings.source = geo::make_frame(args.up, args.front);
  if (!args.prior.empty()) settings.prior = args.prior == "none" ? "" : args.prior;
  settings.texture = args.texture;
  return settings;
}

std::string stage_line(const std::string& name, const geo::StageTimes& t) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%-12s load %6.3f  simplify %6.3f  sample %6.3f  voxelise %6.3f  neighbours %6.3f  prior %6.3f  write %6.3f  total %6.3f s",
                name.c_str(), t.load, t.simplify, t.sample, t.voxelise, t.neighbours, t.prior, t.write, t.total());
  return line;
}

int run(const Arguments& args) {
  const geo::PreprocessSettings settings = resolve_settings(args);
  const auto all = geo::find_shapes(args.input);
  const auto shapes = geo::select_shard(all, geo::parse_shard(args.shard));
  std::printf("%zu shapes (%zu in the collection, shard %s) -> %s, %d jobs\n", shapes.size(), all.size(),
              args.shard.c_str(), args.output.c_str(), args.jobs);

  auvnet::apps::ProgressBar bar(shapes.size());
  const auvnet::Stopwatch clock;
  const auto results = geo::preprocess_batch(shapes, args.output, settings, args.jobs, [&](const geo::ShapeResult& r) {
    for (const std::string& warning : r.warnings) bar.print_problem("warning: " + warning);
    if (r.outcome == geo::Outcome::processed) bar.print(stage_line(r.source.name, r.times));
    if (r.outcome == geo::Outcome::skipped) bar.print(r.source.name + ": already done, skipped");
    if (r.outcome == geo::Outcome::failed) bar.print_problem("error: " + r.error);
    bar.advance(r.source.name);
  });
  bar.finish();
  const double wall = clock.elapsed();

  geo::StageTimes sum;
  int processed = 0, skipped = 0, failed = 0;
  for (const auto& r : results) {
    processed += r.outcome == geo::Outcome::processed;
    skipped += r.outcome == geo::Outcome::skipped;
    failed += r.outcome == geo::Outcome::failed;
    sum += r.times;
  }
  if (processed > 0) std::printf("%s\n", stage_line("mean/shape", sum / processed).c_str());
  std::printf("%zu shapes: %d processed, %d skipped, %d failed in %.1f s\n", results.size(), processed, skipped,
              failed, wall);
  for (const auto& r : results) {
    if (r.outcome == geo::Outcome::failed) std::fprintf(stderr, "  failed: %s\n", r.error.c_str());
  }
  return failed > 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Turns a folder or list of textured meshes into an AUV-Net dataset: per shape, colored "
               "surface points with normals, a colored voxel grid, neighbour lists and prior targets."};
  const CLI::Range positive(1, std::numeric_limits<int>::max());  // counts that 0 or less would make wrong
  Arguments args;
  app.add_option("--input", args.input, "Folder of meshes, .txt list of meshes or folders, or one mesh file")->required();
  app.add_option("--output", args.output, "Dataset folder (created; complete shapes in it are kept)")->required();
  app.add_option("--preset", args.preset, "Preset name (data/configs/NAME.toml) or .toml path: target frame and prior");
  app.add_option("--up", args.up, "Up axis of the input files, e.g. z (default: the preset's, else +y)");
  app.add_option("--front", args.front, "Front axis of the input files, e.g. y (default: the preset's, else +x)");
  app.add_option("--prior", args.prior, "Prior to store, overriding the preset's ('none' for none)");
  app.add_option("--texture", args.texture, "Texture for meshes whose materials name none (e.g. an OBJ without mtllib)");
  app.add_option("--points", args.settings.points, "Surface points per shape")->capture_default_str()->check(positive);
  app.add_option("--voxels", args.settings.voxel_resolution, "Voxel grid resolution")->capture_default_str()->check(positive);
  app.add_option("--radius", args.settings.neighbour_radius, "Neighbour radius (smoothness sigma)")->capture_default_str();
  app.add_option("--neighbours", args.settings.neighbours_per_point, "Neighbours stored per point")->capture_default_str()->check(positive);
  app.add_option("--simplify", args.settings.simplify_faces,
                 "Wrap, simplify to this many faces and bake the lost detail into the texture (0: off)")->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--seed", args.settings.seed, "Seed of every random choice")->capture_default_str();
  app.add_option("--jobs", args.jobs, "Shapes processed in parallel")->capture_default_str()->check(positive);
  app.add_option("--shard", args.shard, "Process shard i of n (i/n) of the sorted collection")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  auvnet::apps::messages_to_stderr();
  return auvnet::apps::run_reporting_errors([&] {
    return run(args);
  });
}
