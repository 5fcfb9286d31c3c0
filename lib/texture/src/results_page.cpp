#include "auvnet/texture/results_page.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/error.h"
#include "auvnet/texture/error.h"
#include "auvnet/texture/transfer.h"
#include "page_assets.h"

namespace fs = std::filesystem;

namespace auvnet::texture {
namespace {

std::string base64(std::string_view bytes) {
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    unsigned value = 0;
    for (size_t k = 0; k < 3; ++k) value = value << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? digits[(value >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw TextureError(file.string() + ": cannot read it for the results page");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

// `file` as a URL relative to the page's folder (percent-encoded, '/' kept), for <img src>.
std::string link(const fs::path& file, const fs::path& page_folder) {
  const fs::path relative = fs::weakly_canonical(file).lexically_relative(fs::weakly_canonical(page_folder));
  const std::string path = (relative.empty() ? file : relative).generic_string();
  std::string out;
  for (const unsigned char c : path) {
    if (std::isalnum(c) || std::string_view("-._~/").find(static_cast<char>(c)) != std::string_view::npos) {
      out += static_cast<char>(c);
    } else {
      static const char hex[] = "0123456789ABCDEF";
      out += '%', out += hex[c >> 4], out += hex[c & 15];
    }
  }
  return out;
}

fs::path glb_of(const ResultsPage& page, const std::string& name) {
  const fs::path glb = page.exports / name / "model.glb";
  if (!fs::is_regular_file(glb)) throw TextureError(glb.string() + ": no exported model for the results page");
  return glb;
}

// A shape's images in the order a reader looks at them: chart-0, chart-1, ..., then the atlas.
std::vector<fs::path> images_of(const fs::path& folder) {
  std::vector<std::pair<int, fs::path>> charts;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("chart-", 0) == 0 && entry.path().extension() == ".png") {
      try {
        charts.emplace_back(std::stoi(name.substr(6)), entry.path());
      } catch (const std::exception&) {
        // not one of ours (chart-x.png): leave it out
      }
    }
  }
  std::sort(charts.begin(), charts.end());
  std::vector<fs::path> images;
  for (const auto& [index, path] : charts) images.push_back(path);
  if (fs::exists(folder / "atlas.png")) images.push_back(folder / "atlas.png");
  return images;
}

void figure(std::ostringstream& html, const fs::path& image, const std::string& caption, const fs::path& page_folder) {
  const std::string src = link(image, page_folder);
  html << "<figure><a href=\"" << src << "\"><img src=\"" << src << "\" alt=\"" << escaped(caption) << "\"></a>"
       << "<figcaption>" << escaped(caption) << "</figcaption></figure>\n";
}

std::string view(const std::string& geometry, const std::string& texture, const std::string& label) {
  std::string tag = "<model-viewer data-geometry=\"" + escaped(geometry) + "\"";
  if (!texture.empty()) tag += " data-texture=\"" + escaped(texture) + "\"";
  // eager: views below the fold load too; the turn starts at once.
  return tag + " alt=\"" + escaped(label) + "\" camera-controls auto-rotate auto-rotate-delay=\"0\" " +
         "rotation-per-second=\"20deg\" interaction-prompt=\"none\" loading=\"eager\" shadow-intensity=\"1\">" +
         "</model-viewer>";
}

const char* const kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 24px; color: #222; background: #fff; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 1.6em; } h3 { margin: 0 0 6px; font-size: 1em; }
model-viewer { width: 320px; height: 240px; background-color: #e9edf1; border-radius: 4px; }
model-viewer.failed { outline: 3px solid #c0392b; }
model-viewer.shown::part(default-progress-bar) { display: none; }
.shape { display: flex; gap: 14px; align-items: flex-start; margin-bottom: 18px; flex-wrap: wrap; }
figure { margin: 0; text-align: center; font-size: 0.8em; }
figure img { height: 240px; image-rendering: pixelated; border: 1px solid #ccc; background: #f4f4f4; }
table.transfer td model-viewer { width: 220px; height: 165px; }
table.transfer th { font-weight: 600; padding: 4px; }
.images { display: flex; gap: 14px; flex-wrap: wrap; }
.images figure img { height: auto; max-width: 480px; }
)";

}  // namespace

ResultsPage export_page(const fs::path& exports) {
  ResultsPage page;
  page.title = "auv-export: " + exports.lexically_normal().generic_string();
  page.exports = exports;
  page.shapes = exported_shapes(exports);
  return page;
}

void write_results_page(const fs::path& html_file, const ResultsPage& page) {
  const fs::path folder = html_file.has_parent_path() ? html_file.parent_path() : fs::path(".");
  // The models, each once: the rows' shapes and both sides of the grid.
  std::set<std::string> embedded(page.shapes.begin(), page.shapes.end());
  embedded.insert(page.grid_geometries.begin(), page.grid_geometries.end());
  embedded.insert(page.grid_textures.begin(), page.grid_textures.end());
  nlohmann::json models = nlohmann::json::object();
  for (const std::string& name : embedded) models[name] = base64(read_file(glb_of(page, name)));
  for (const PageImage& image : page.images) {
    if (!fs::is_regular_file(image.file)) throw TextureError(image.file.string() + ": no such image for the results page");
  }
  if (page.grid_geometries.empty() != page.grid_textures.empty()) {
    throw TextureError(html_file.string() + ": a transfer table needs both its geometries and its textures");
  }

  const bool views = !embedded.empty();  // a page of images only needs no viewer
  std::ostringstream html;
  html << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" << escaped(page.title)
       << "</title>\n<style>" << kStyle << "</style>\n";
  // A classic script (not the ES module) from a data: URL: it runs on a page opened from a file,
  // and its text needs no escaping inside the page (it holds "<!--"). Chromium takes data: URLs up
  // to 2 MiB; this one is 1.4 MiB.
  if (views) html << "<script src=\"data:text/javascript;base64," << base64(model_viewer_script()) << "\"></script>\n";
  html << "</head><body>\n<h1>" << escaped(page.title) << "</h1>\n"
       << (views ? "<p>Drag a view to turn it, scroll or pinch to zoom; click an image for its full size.</p>\n"
                 : "<p>Click an image for its full size.</p>\n");
  if (!page.shapes.empty()) {
    html << "<h2>Shapes: aligned UVs, one image per chart, the atlas</h2>\n";
    for (const std::string& name : page.shapes) {
      html << "<div class=\"shape\"><div><h3>" << escaped(name) << "</h3>" << view(name, "", name) << "</div>\n";
      for (const fs::path& image : images_of(page.exports / name)) figure(html, image, image.stem().string(), folder);
      html << "</div>\n";
    }
  }
  if (!page.grid_geometries.empty()) {
    html << "<h2>Transfer: row = geometry, column = texture</h2>\n<table class=\"transfer\"><tr><th></th>";
    for (const std::string& t : page.grid_textures) html << "<th>" << escaped(t) << "</th>";
    html << "</tr>\n";
    for (const std::string& g : page.grid_geometries) {
      html << "<tr><th>" << escaped(g) << "</th>";
      for (const std::string& t : page.grid_textures) html << "<td>" << view(g, t, g + " in " + t + "'s texture") << "</td>";
      html << "</tr>\n";
    }
    html << "</table>\n";
  }
  if (!page.images.empty()) {
    html << "<h2>Images</h2>\n<div class=\"images\">\n";
    for (const PageImage& image : page.images) figure(html, image.file, image.caption, folder);
    html << "</div>\n";
  }
  // Base64 and JSON-escaped names hold no "</" but a name could: escape it so the data stays data.
  std::string data = models.dump();
  for (size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at)) data.replace(at, 2, "<\\/");
  if (views) {
    html << "<script type=\"application/json\" id=\"auvnet-models\">" << data << "</script>\n"
         << "<script>\n" << results_page_script() << "</script>\n";
  }
  html << "</body></html>\n";
  try {
    geometry::write_text_atomically(html_file, html.str());
  } catch (const geometry::GeometryError& e) {
    throw TextureError(e.what());
  }
}

}  // namespace auvnet::texture
