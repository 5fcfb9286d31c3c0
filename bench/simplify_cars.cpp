// Simplification with detail baked into texture (issue 9) over the shared VDrift cars: per car,
// faces before/after, closed, manifold, Hausdorff distance / bounding-box diagonal both ways,
// colour error of the baked mesh against the original, seconds; then the means. Optional
// before/after preview renders. Prints a Markdown table for docs/results.md.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "auvnet/common/stopwatch.h"
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/import.h"
#include "auvnet/geometry/simplify_and_bake.h"
#include "auvnet/geometry/surface_distance.h"
#include "auvnet/geometry/topology.h"
#include "auvnet/geometry/wrap.h"
#include "auvnet/texture/render.h"

namespace geo = auvnet::geometry;

namespace {

struct Row {
  std::string name;
  int faces_before = 0, wrap_faces = 0, faces_after = 0, charts = 0;
  bool closed = false, manifold = false;
  int components = 0;
  double to_original = 0, from_original = 0;  // Hausdorff / diagonal: baked -> original, original -> baked
  geo::ColorError color;                      // original points vs the baked mesh
  geo::SimplifyTimes times;
  double seconds = 0;                         // simplify_and_bake, wall
};

// Before (top) and after (bottom), from the front left and the rear right (game axes: z up, y forward).
void write_preview(const geo::Mesh& before, const geo::Mesh& after, const std::filesystem::path& path) {
  const Eigen::Vector3d up(0, 0, 1);
  const Eigen::Vector3d views[2] = {{-1.0, 1.2, 0.6}, {1.0, -1.2, 0.6}};
  cv::Mat rows[2];
  for (int r = 0; r < 2; ++r) {
    const geo::Mesh& mesh = r == 0 ? before : after;
    cv::hconcat(auvnet::texture::render_preview(mesh, views[0], up, 480, 360),
                auvnet::texture::render_preview(mesh, views[1], up, 480, 360), rows[r]);
  }
  cv::Mat image;
  cv::vconcat(rows[0], rows[1], image);
  std::filesystem::create_directories(path.parent_path());
  cv::imwrite(path.string(), image);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Simplifies and bakes every shared VDrift car and prints quality and speed figures."};
  std::string cars = "../shared/data/cars-vdrift", render_dir;
  std::vector<std::string> only, render;
  geo::SimplifyOptions options;
  int samples = 50000;
  double match_divisor = 500.0;
  app.add_option("--cars", cars, "Folder of the cars (with index.txt)")->capture_default_str();
  app.add_option("--only", only, "Process only these cars");
  app.add_option("--faces", options.target_faces, "Target face count")->capture_default_str();
  app.add_option("--alpha", options.relative_alpha, "alpha = diagonal / this")->capture_default_str();
  app.add_option("--offset", options.relative_offset, "offset = diagonal / this")->capture_default_str();
  app.add_option("--size", options.texture_size, "Atlas size in texels")->capture_default_str();
  app.add_option("--detail", options.detail_strength, "Detail shading strength (0: colours only)")->capture_default_str();
  app.add_option("--threads", options.threads, "Baking threads (0: all)")->capture_default_str();
  app.add_option("--samples", samples, "Points per Hausdorff and colour measurement")->capture_default_str();
  app.add_option("--match", match_divisor, "Colour counterparts within diagonal / this")->capture_default_str();
  app.add_option("--render", render, "Cars to render before/after");
  app.add_option("--render-dir", render_dir, "Where the renders go (PNG)");
  CLI11_PARSE(app, argc, argv);

  std::vector<std::string> names;
  std::ifstream index(std::filesystem::path(cars) / "index.txt");
  for (std::string name; index >> name;) {
    if (only.empty() || std::find(only.begin(), only.end(), name) != only.end()) names.push_back(name);
  }
  if (names.empty()) {
    std::fprintf(stderr, "no cars found under %s\n", cars.c_str());
    return 2;
  }

  std::printf("| car | faces in | wrap | out | charts | closed | manifold | H(out→in)/d | H(in→out)/d | "
              "MAE R | G | B | A | MAE | matched | MAE all | wrap s | simplify s | atlas s | bake s | total s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<Row> rows;
  int failed = 0;
  for (const std::string& name : names) {
    const std::filesystem::path file = std::filesystem::path(cars) / name / "model.obj";
    try {
      const geo::Mesh original = geo::load_mesh(file);
      const auvnet::Stopwatch clock;
      const geo::SimplifyResult result = geo::simplify_and_bake(original, options, file.string());
      Row row;
      row.seconds = clock.elapsed();
      const geo::Mesh& baked = result.mesh;
      row.name = name;
      row.faces_before = static_cast<int>(original.F.rows());
      row.wrap_faces = result.wrap_faces;
      row.faces_after = static_cast<int>(baked.F.rows());
      row.charts = result.charts;
      row.times = result.times;
      const geo::Topology topology = geo::mesh_topology(baked.F, baked.V.rows());
      row.closed = topology.closed();
      row.manifold = topology.manifold();
      row.components = topology.components;
      const double diagonal = geo::bounding_box_diagonal(original.V);
      row.to_original = geo::hausdorff_distance(baked.V, baked.F, original.V, original.F, samples, 1) / diagonal;
      row.from_original = geo::hausdorff_distance(original.V, original.F, baked.V, baked.F, samples, 2) / diagonal;
      row.color = geo::color_error(original, baked, samples, 3, diagonal / match_divisor);
      std::printf("| %s | %d | %d | %d | %d | %s | %s | %.4f | %.4f | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f%% | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n",
                  name.c_str(), row.faces_before, row.wrap_faces, row.faces_after, row.charts, row.closed ? "yes" : "NO",
                  row.manifold ? "yes" : "NO", row.to_original, row.from_original, row.color.matched[0],
                  row.color.matched[1], row.color.matched[2], row.color.matched[3], row.color.mean(),
                  100.0 * row.color.matched_fraction, row.color.all.mean(),
                  row.times.wrap, row.times.simplify, row.times.atlas, row.times.bake, row.seconds);
      std::fflush(stdout);
      if (!render_dir.empty() && std::find(render.begin(), render.end(), name) != render.end()) {
        write_preview(original, baked, std::filesystem::path(render_dir) / (name + ".png"));
        cv::Mat bgra;
        cv::cvtColor(baked.materials[0].texture, bgra, cv::COLOR_RGBA2BGRA);
        cv::imwrite((std::filesystem::path(render_dir) / (name + "_atlas.png")).string(), bgra);
      }
      rows.push_back(row);
    } catch (const geo::GeometryError& e) {
      std::printf("| %s | failed: %s |\n", name.c_str(), e.what());
      ++failed;
    }
  }
  if (rows.empty()) return 1;

  Row mean;
  int closed = 0, manifold = 0, within = 0;
  const Row* worst_h = &rows[0];
  const Row* worst_c = &rows[0];
  const Row* slowest = &rows[0];
  for (const Row& row : rows) {
    mean.faces_before += row.faces_before, mean.wrap_faces += row.wrap_faces, mean.faces_after += row.faces_after;
    mean.to_original += row.to_original, mean.from_original += row.from_original;
    mean.color.matched += row.color.matched, mean.color.all += row.color.all;
    mean.color.matched_fraction += row.color.matched_fraction;
    mean.times.wrap += row.times.wrap, mean.times.simplify += row.times.simplify;
    mean.times.atlas += row.times.atlas, mean.times.bake += row.times.bake, mean.seconds += row.seconds;
    closed += row.closed, manifold += row.manifold;
    within += row.faces_after <= options.target_faces;
    if (std::max(row.to_original, row.from_original) > std::max(worst_h->to_original, worst_h->from_original)) worst_h = &row;
    if (row.color.mean() > worst_c->color.mean()) worst_c = &row;
    if (row.seconds > slowest->seconds) slowest = &row;
  }
  const double n = static_cast<double>(rows.size());
  std::printf("| **mean** | %.0f | %.0f | %.0f | | %d/%zu | %d/%zu | %.4f | %.4f | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f%% | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n",
              mean.faces_before / n, mean.wrap_faces / n, mean.faces_after / n, closed, rows.size(), manifold, rows.size(),
              mean.to_original / n, mean.from_original / n, mean.color.matched[0] / n, mean.color.matched[1] / n,
              mean.color.matched[2] / n, mean.color.matched[3] / n, mean.color.mean() / n,
              100.0 * mean.color.matched_fraction / n, mean.color.all.mean() / n, mean.times.wrap / n,
              mean.times.simplify / n, mean.times.atlas / n, mean.times.bake / n, mean.seconds / n);
  std::printf("\n%zu cars, %d failed; %d within %d faces; worst Hausdorff/d %s %.4f; worst colour MAE %s %.2f; "
              "slowest %s %.2f s\n",
              rows.size(), failed, within, options.target_faces, worst_h->name.c_str(),
              std::max(worst_h->to_original, worst_h->from_original), worst_c->name.c_str(), worst_c->color.mean(),
              slowest->name.c_str(), slowest->seconds);
  return failed > 0 ? 1 : 0;
}
