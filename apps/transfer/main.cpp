// auv-transfer: shapes dressed in each other's aligned textures (the paper's Sec. 3.3), from the
// folders that auv-export wrote.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/export.h"
#include "auvnet/texture/render.h"
#include "auvnet/texture/transfer.h"

namespace fs = std::filesystem;
namespace texture = auvnet::texture;

namespace {

// The first `count` shape folders of the export (by name), for --grid.
std::vector<std::string> first_exported(const fs::path& exports, size_t count) {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(exports)) {
    if (fs::exists(entry.path() / "model.obj")) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Texture transfer: every exported geometry given every chosen shape's aligned texture. Writes "
               "OUT/transfer.obj (+ .mtl, PNGs) and OUT/transfer.glb with the hybrids in a grid (row: geometry, "
               "column: texture), and OUT/transfer.png, a rendered sheet of them."};
  fs::path exports, out;
  std::vector<std::string> geometries, textures;
  size_t grid = 0;
  int cell = 320;
  app.add_option("--exports", exports, "Folder written by auv-export")->required()->check(CLI::ExistingDirectory);
  app.add_option("--geometry", geometries, "Shapes whose geometry is used (names)")->delimiter(',');
  app.add_option("--texture", textures, "Shapes whose textures are used (names)")->delimiter(',');
  app.add_option("--grid", grid, "Instead: the first N exported shapes, each with every one's texture");
  app.add_option("--out", out, "Output folder")->required();
  app.add_option("--cell", cell, "Width in pixels of one rendered hybrid")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  spdlog::set_pattern("%^%l%$: %v");
  try {
    if (grid > 0) geometries = textures = first_exported(exports, grid);
    if (geometries.empty() || textures.empty()) throw std::runtime_error("name --geometry and --texture, or --grid N");
    fs::create_directories(out);
    const auvnet::geometry::Mesh hybrids = texture::transfer_grid(exports, geometries, textures);
    auvnet::geometry::write_obj(out / "transfer.obj", hybrids);
    auvnet::geometry::write_glb(out / "transfer.glb", hybrids);
    std::vector<unsigned char> png;
    cv::imencode(".png", render_sheet(exports, geometries, textures, cell), png);
    auvnet::geometry::write_text_atomically(out / "transfer.png", std::string(png.begin(), png.end()));
    spdlog::info("{} x {} hybrids: {}", geometries.size(), textures.size(), (out / "transfer.{obj,glb,png}").string());
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
