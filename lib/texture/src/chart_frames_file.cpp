#include "auvnet/texture/chart_frames.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/error.h"
#include "auvnet/texture/error.h"

// The frames' file and arithmetic, apart from their fitting (chart_frames.cpp): nothing here
// calls the learner, so fuzz/ builds the reader without the texture library.
namespace fs = std::filesystem;
using nlohmann::json;

namespace auvnet::texture {

Eigen::Vector2d ChartFrames::to_texture(int chart, const Eigen::Vector2d& uv) const {
  const Eigen::Vector2d t = (uv - lo[chart]).cwiseQuotient(hi[chart] - lo[chart]);
  return t.cwiseMax(0.0).cwiseMin(1.0);
}

fs::path chart_frames_file(const fs::path& run) { return run / "chart_frames.json"; }

ChartFrames read_chart_frames(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw TextureError(file.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  ChartFrames frames;
  try {
    const json document = json::parse(text.str());  // kept alive: the loop reads into it
    for (const json& chart : document.at("charts")) {
      const auto lo = chart.at("lo").get<std::vector<double>>(), hi = chart.at("hi").get<std::vector<double>>();
      if (lo.size() != 2 || hi.size() != 2 || !(hi[0] > lo[0] && hi[1] > lo[1])) {
        throw TextureError(file.string() + ": a chart's box is not lo < hi in both coordinates");
      }
      frames.lo.emplace_back(lo[0], lo[1]);
      frames.hi.emplace_back(hi[0], hi[1]);
    }
  } catch (const json::exception& e) {
    throw TextureError(file.string() + ": malformed (" + e.what() + ")");
  }
  if (frames.charts() == 0) throw TextureError(file.string() + ": lists no charts");
  return frames;
}

void write_chart_frames(const fs::path& file, const ChartFrames& frames) {
  json charts = json::array();
  for (int k = 0; k < frames.charts(); ++k) {
    charts.push_back({{"lo", {frames.lo[k].x(), frames.lo[k].y()}}, {"hi", {frames.hi[k].x(), frames.hi[k].y()}}});
  }
  try {
    geometry::write_text_atomically(file, json{{"charts", charts}}.dump(2) + "\n");
  } catch (const geometry::GeometryError& e) {
    throw TextureError(e.what());
  }
}

}  // namespace auvnet::texture
