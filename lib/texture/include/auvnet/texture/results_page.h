#pragma once
// A page to look at results in the browser (index.html), for the folders auv-export and
// auv-transfer write:
//   - a row per exported shape: its model.glb turnable (drag to turn, it turns by itself), its
//     chart images and atlas beside it;
//   - the transfer grid as a table of turnable views (row: geometry, column: texture);
//   - any further images (auv-eval's label images), each with its caption.
// The page opens from the file system with no server. Browsers refuse fetch() and module scripts
// for file:// URLs, so the viewer (model-viewer, third_party/model-viewer, compiled into this
// library) and the GLBs are embedded in the page; the PNGs, which an <img> may show from a file,
// are linked relative to it. A hybrid of the grid is made in the browser as auv-transfer makes it:
// the geometry's GLB with each chart's image taken from the texture shape's GLB (same chart
// names), so each shape's GLB is embedded once however large the grid.
#include <filesystem>
#include <string>
#include <vector>

namespace auvnet::texture {

struct PageImage {
  std::string caption;
  std::filesystem::path file;  // a PNG (or any image a browser shows); linked relative to the page
};

struct ResultsPage {
  std::string title;
  // The auv-export folder: EXPORTS/NAME/model.glb, chart-K.png, atlas.png.
  std::filesystem::path exports;
  // A row per shape: the turnable model.glb, then its chart images and atlas.
  std::vector<std::string> shapes;
  // The transfer table: cell (r, c) is grid_geometries[r]'s model with grid_textures[c]'s chart
  // images. Both empty: no table.
  std::vector<std::string> grid_geometries, grid_textures;
  std::vector<PageImage> images;  // shown last, in this order
};

// The page of an export: every shape exported into `exports` (exported_shapes), one row each.
ResultsPage export_page(const std::filesystem::path& exports);

// Writes `page` to `html` (written whole to a temporary name, then renamed). Every named shape
// must have its model.glb in page.exports and every image must exist: else TextureError naming
// the missing file, and nothing is written.
void write_results_page(const std::filesystem::path& html, const ResultsPage& page);

}  // namespace auvnet::texture
