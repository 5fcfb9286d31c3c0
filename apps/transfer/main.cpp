// auv-transfer: shapes dressed in each other's aligned textures (the paper's Sec. 3.3), from the
// folders that auv-export wrote.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/export.h"
#include "auvnet/geometry/frame.h"
#include "auvnet/learn/cpu_allocator.h"
#include "auvnet/texture/new_shapes.h"
#include "auvnet/texture/render.h"
#include "auvnet/texture/results_page.h"
#include "auvnet/texture/transfer.h"
#include "cli_errors.h"

namespace fs = std::filesystem;
namespace texture = auvnet::texture;

namespace {

// The first `count` shape folders of the export (by name), for --grid.
std::vector<std::string> first_exported(const fs::path& exports, size_t count) {
  std::vector<std::string> names = texture::exported_shapes(exports);
  if (names.size() < count) {
    throw std::runtime_error(exports.string() + ": " + std::to_string(names.size()) + " exported shapes, --grid asks for " +
                             std::to_string(count));
  }
  names.resize(count);
  return names;
}

// Rows: geometries, columns: textures, each hybrid seen from the front left (normalised frame:
// y up, x front), the diagonal being each shape in its own texture.
cv::Mat render_sheet(const fs::path& exports, const std::vector<std::string>& geometries,
                     const std::vector<std::string>& textures, int cell) {
  std::vector<std::vector<cv::Mat>> rows;
  for (const std::string& g : geometries) {
    rows.emplace_back();
    for (const std::string& t : textures) {
      rows.back().push_back(texture::render_preview(texture::transfer(exports, g, t), Eigen::Vector3d(1.0, 0.55, 1.1),
                                                    Eigen::Vector3d::UnitY(), cell, cell * 3 / 4));
    }
  }
  return texture::contact_sheet(rows, geometries, textures);
}

// The hybrids of `geometries` x `textures` into OUT/transfer.{obj,glb,png}.
void write_transfer(const fs::path& exports, const std::vector<std::string>& geometries,
                    const std::vector<std::string>& textures, const fs::path& out, int cell) {
  fs::create_directories(out);
  // Everything made before anything is written: a failure leaves no mix of new and old outputs.
  const auvnet::geometry::Mesh hybrids = texture::transfer_grid(exports, geometries, textures);
  std::vector<unsigned char> png;
  cv::imencode(".png", render_sheet(exports, geometries, textures, cell), png);
  auvnet::geometry::write_obj(out / "transfer.obj", hybrids);
  auvnet::geometry::write_glb(out / "transfer.glb", hybrids);
  auvnet::geometry::write_text_atomically(out / "transfer.png", std::string(png.begin(), png.end()));
  texture::ResultsPage page;
  page.title = "Transfer: " + std::to_string(geometries.size()) + " x " + std::to_string(textures.size()) + " hybrids";
  page.exports = exports;
  page.grid_geometries = geometries;
  page.grid_textures = textures;
  page.images.push_back({"transfer.png: the same grid rendered", out / "transfer.png"});
  texture::write_results_page(out / "index.html", page);
  spdlog::info("{} x {} hybrids: {}, to look at: {}", geometries.size(), textures.size(),
               (out / "transfer.{obj,glb,png}").string(), (out / "index.html").string());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Texture transfer: exported geometries given chosen shapes' aligned textures. Writes "
               "OUT/transfer.obj (+ .mtl, PNGs) and OUT/transfer.glb with the hybrids in a grid (row: geometry, "
               "column: texture), OUT/transfer.png, a rendered sheet of them, and OUT/index.html, a page of turnable "
               "views of them. With --fit, new meshes are "
               "first fitted to a run and exported (OUT/dataset, OUT/fit, EXPORTS/NAME) and are the geometries."};
  fs::path exports, out;
  std::string up, front;
  std::vector<std::string> geometries, textures;
  size_t grid = 0;
  int cell = 320;
  texture::NewShapesOptions fitting;
  app.add_option("--exports", exports, "Folder written by auv-export")->required();
  app.add_option("--geometry", geometries, "Shapes whose geometry is used (names)")->delimiter(',');
  app.add_option("--texture", textures, "Shapes whose textures are used (names)")->delimiter(',');
  app.add_option("--grid", grid, "Instead: the first N exported shapes, each with every one's texture");
  app.add_option("--out", out, "Output folder")->required();
  app.add_option("--cell", cell, "Width in pixels of one rendered hybrid")->capture_default_str()->check(CLI::Range(8, 4096));
  app.add_option("--fit", fitting.meshes, "New meshes to fit to --run first")->check(CLI::ExistingFile)->delimiter(',');
  app.add_option("--run", fitting.run, "With --fit: the trained run (auv-fit --out; only read)");
  app.add_option("--up", up, "With --fit: up axis of the new meshes, e.g. z (default: the run dataset's source axes)");
  app.add_option("--front", front, "With --fit: front axis of the new meshes, e.g. y (default: the run dataset's)");
  app.add_option("--epochs", fitting.epochs, "With --fit: epochs of the run's last stage")->capture_default_str();
  app.add_option("--copies", fitting.copies, "With --fit: copies of each new mesh per epoch (0: as many as the run's "
                                             "shapes together)")->capture_default_str();
  app.add_option("--size", fitting.texture.size, "With --fit: chart image size")->capture_default_str();
  app.add_option("--threads", fitting.threads, "With --fit: CPU threads for LibTorch (0: all)");
  app.add_option("--seed", fitting.seed, "With --fit: seed of the fit")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  auvnet::apps::messages_to_stderr();
  return auvnet::apps::run_reporting_errors([&] {
    // Every name and axis is checked here, not after the minutes of a fit.
    if (!fitting.meshes.empty() && !geometries.empty()) {
      throw std::runtime_error("--geometry: with --fit the geometries are the fitted meshes; leave it out");
    }
    texture::check_exported(exports, geometries, "--geometry");
    texture::check_exported(exports, textures, "--texture");
    if (up.empty() != front.empty()) throw std::runtime_error("give both --up and --front, or neither");
    if (!up.empty() && fitting.meshes.empty()) throw std::runtime_error("--up/--front: only for the meshes of --fit");
    if (!up.empty()) fitting.source = auvnet::geometry::make_frame(up, front);
    if (!fitting.meshes.empty()) {
      if (fitting.run.empty()) throw std::runtime_error("--fit needs the --run to fit to");
      auvnet::learn::use_caching_cpu_allocator();  // as auv-fit: the fit's steps reuse their buffers
      fitting.out = out;
      fitting.exports = exports;
      const texture::NewShapesReport report =
          texture::fit_new_shapes(fitting, [](const std::string& line) { std::printf("%s\n", line.c_str()); });
      std::printf("fitted %zu new shapes (%s): preprocess %.1f s, fit %.1f s, export %.1f s\n", report.names.size(),
                  report.textured ? "textured" : "untextured, no colour loss", report.preprocess_seconds,
                  report.fit_seconds, report.export_seconds);
      geometries = report.names;
      if (textures.empty()) return 0;
    }
    if (grid > 0) geometries = textures = first_exported(exports, grid);
    if (geometries.empty() || textures.empty()) throw std::runtime_error("name --geometry and --texture, or --grid N");
    write_transfer(exports, geometries, textures, out, cell);
    return 0;
  });
}
