// The results page's HTML (results_page.h) without a browser: what it embeds and links, and its
// errors. tests/viewer opens real pages in Chromium.
#include "auvnet/texture/results_page.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "auvnet/texture/error.h"

namespace fs = std::filesystem;

namespace auvnet::texture {
namespace {

void write_bytes(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++n;
  return n;
}

// An export folder as the page reads it: NAME/model.glb (any bytes: the page does not parse them
// here), chart images and an atlas.
fs::path fake_export(const std::string& test) {
  const fs::path exports = fs::temp_directory_path() / ("auvnet_results_page_" + test) / "export";
  fs::remove_all(exports.parent_path());
  write_bytes(exports / "A" / "model.glb", "glTF-A");  // base64: Z2xURi1B
  write_bytes(exports / "A" / "model.obj", "");
  write_bytes(exports / "A" / "chart-1.png", "png");
  write_bytes(exports / "A" / "chart-0.png", "png");
  write_bytes(exports / "A" / "atlas.png", "png");
  write_bytes(exports / "B c" / "model.glb", "glTF-B");  // base64: Z2xURi1C
  write_bytes(exports / "B c" / "model.obj", "");
  write_bytes(exports / "B c" / "chart-0.png", "png");
  return exports;
}

TEST(ResultsPage, EmbedsEachModelOnceAndLinksTheImagesRelativeToThePage) {
  const fs::path exports = fake_export("embeds");
  ResultsPage page = export_page(exports);
  ASSERT_EQ(page.shapes, (std::vector<std::string>{"A", "B c"}));
  page.grid_geometries = {"A", "B c"};
  page.grid_textures = {"B c", "A"};
  write_results_page(exports / "index.html", page);
  const std::string html = read_text(exports / "index.html");
  // A row and two grid cells show A, yet its GLB is in the page once.
  EXPECT_EQ(count(html, "Z2xURi1B"), 1u);
  EXPECT_EQ(count(html, "Z2xURi1C"), 1u);
  EXPECT_EQ(count(html, "data-geometry=\"A\""), 3u);  // its row, and its row of the table
  EXPECT_EQ(count(html, "data-texture=\"A\""), 2u);   // the table's column A
  // Images: chart order by number, the atlas last; a space in a folder name percent-encoded.
  const size_t chart0 = html.find("src=\"A/chart-0.png\""), chart1 = html.find("src=\"A/chart-1.png\"");
  ASSERT_NE(chart0, std::string::npos);
  ASSERT_NE(chart1, std::string::npos);
  EXPECT_LT(chart0, chart1);
  EXPECT_LT(chart1, html.find("src=\"A/atlas.png\""));
  EXPECT_NE(html.find("src=\"B%20c/chart-0.png\""), std::string::npos);
  // The viewer (a classic script from a data: URL) and the page's own script are in it.
  EXPECT_EQ(count(html, "<script src=\"data:text/javascript;base64,"), 1u);
  EXPECT_NE(html.find("window.auvnetPage"), std::string::npos);
}

TEST(ResultsPage, AnImagePageCarriesNoViewerAndEscapesItsCaptions) {
  const fs::path exports = fake_export("images");
  ResultsPage page;
  page.title = "labels <A & B>";
  page.images.push_back({"chart \"0\"", exports / "A" / "chart-0.png"});
  write_results_page(exports.parent_path() / "page" / "index.html", page);
  const std::string html = read_text(exports.parent_path() / "page" / "index.html");
  EXPECT_EQ(html.find("data:text/javascript"), std::string::npos);
  EXPECT_EQ(html.find("<model-viewer"), std::string::npos);
  EXPECT_NE(html.find("<title>labels &lt;A &amp; B&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("chart &quot;0&quot;"), std::string::npos);
  EXPECT_NE(html.find("src=\"../export/A/chart-0.png\""), std::string::npos);
}

TEST(ResultsPage, AMissingModelOrImageIsNamedAndNothingIsWritten) {
  const fs::path exports = fake_export("missing");
  ResultsPage page = export_page(exports);
  page.shapes.push_back("C");
  const fs::path html = exports / "index.html";
  try {
    write_results_page(html, page);
    FAIL() << "no error for a shape without model.glb";
  } catch (const TextureError& e) {
    EXPECT_NE(std::string(e.what()).find((exports / "C" / "model.glb").string()), std::string::npos) << e.what();
  }
  page.shapes.pop_back();
  page.images.push_back({"gone", exports / "gone.png"});
  EXPECT_THROW(write_results_page(html, page), TextureError);
  EXPECT_FALSE(fs::exists(html));
  page.images.clear();
  page.grid_geometries = {"A"};  // a table needs both sides
  EXPECT_THROW(write_results_page(html, page), TextureError);
  EXPECT_FALSE(fs::exists(html));
}

}  // namespace
}  // namespace auvnet::texture
