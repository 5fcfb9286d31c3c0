#include "auvnet/texture/training_views.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/export.h"
#include "auvnet/texture/error.h"
#include "auvnet/texture/render.h"
#include "dataset_shapes.h"

namespace fs = std::filesystem;

namespace auvnet::texture {
namespace {

nlohmann::json point_json(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// cameras.json's text; each camera checked on the way (projection() throws for a bad one).
std::string cameras_json(const std::vector<Camera>& cameras) {
  nlohmann::json list = nlohmann::json::array();
  for (size_t i = 0; i < cameras.size(); ++i) {
    const Camera& camera = cameras[i];
    const Eigen::Matrix<double, 3, 4> P = camera.projection();
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) rows.push_back({P(r, 0), P(r, 1), P(r, 2), P(r, 3)});
    list.push_back({{"file", view_file_name(i, cameras.size())},
                    {"eye", point_json(camera.eye)},
                    {"target", point_json(camera.target)},
                    {"up", point_json(camera.up)},
                    {"fov_degrees", camera.fov_degrees},
                    {"size", camera.size},
                    {"projection", rows}});
  }
  const nlohmann::json document = {
      {"convention",
       "projection P = K [R | t]: P (X, 1) = depth (x, y, 1), pixel x to the right, y down, origin "
       "at the top-left corner, pixel centres at +0.5; depth along the view axis"},
      {"cameras", list}};
  return document.dump(2) + "\n";
}

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw TextureError(file.string() + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Eigen::Vector3d json_point(const nlohmann::json& value) {
  return {value.at(0).get<double>(), value.at(1).get<double>(), value.at(2).get<double>()};
}

}  // namespace

std::string view_file_name(size_t index, size_t count) {
  const size_t digits = std::max<size_t>(2, std::to_string(count > 0 ? count - 1 : 0).size());
  std::string number = std::to_string(index);
  number.insert(0, digits > number.size() ? digits - number.size() : 0, '0');
  return "view_" + number + ".png";
}

std::vector<Camera> read_training_cameras(const fs::path& views) {
  const fs::path file = views / "cameras.json";
  if (!fs::is_regular_file(file)) throw TextureError(file.string() + ": no such file (render the views with auv-svr render)");
  std::vector<Camera> cameras;
  try {
    const nlohmann::json list = nlohmann::json::parse(file_text(file)).at("cameras");
    for (const nlohmann::json& entry : list) {
      Camera camera;
      camera.eye = json_point(entry.at("eye"));
      camera.target = json_point(entry.at("target"));
      camera.up = json_point(entry.at("up"));
      camera.fov_degrees = entry.at("fov_degrees").get<double>();
      camera.size = entry.at("size").get<int>();
      if (entry.at("file").get<std::string>() != view_file_name(cameras.size(), list.size())) {
        throw TextureError("camera " + std::to_string(cameras.size()) + " names another view file");
      }
      camera.projection();  // throws for a camera that cannot be
      cameras.push_back(camera);
    }
  } catch (const std::exception& e) {  // nlohmann::json's errors, TextureError
    throw TextureError(file.string() + ": not a list of cameras written by auv-svr render (" + e.what() + ")");
  }
  if (cameras.empty()) throw TextureError(file.string() + ": no cameras");
  return cameras;
}

std::vector<RenderedShapeReport> write_training_views(const TrainingViewOptions& options,
                                                      const TrainingViewCallbacks& callbacks) {
  auto say = [&](const std::string& text) {
    if (callbacks.message) callbacks.message(text);
  };
  if (options.cameras.empty()) throw TextureError("training views without cameras: give at least one");
  const std::string cameras = cameras_json(options.cameras);
  const std::vector<geometry::ManifestEntry> entries = dataset_entries(options.dataset, options.shapes);
  const fs::path cameras_file = options.out / "cameras.json";
  if (fs::exists(cameras_file) && file_text(cameras_file) != cameras) {
    throw TextureError(cameras_file.string() + " holds other cameras than these: render into a new folder (or " +
                       "remove the old views), so that all views in one folder come from the same cameras");
  }
  // A killed run leaves its unfinished shape folder under a temporary name: removed, the shape redone.
  for (const fs::path& stale : geometry::remove_stale_temporaries(options.out)) {
    say("removed " + stale.string() + ", left by a run that did not finish");
  }
  try {
    geometry::write_text_atomically(cameras_file, cameras);
  } catch (const geometry::GeometryError& e) {
    throw TextureError(e.what());
  }
  return for_each_shape<RenderedShapeReport>(
      options.dataset, entries, say, callbacks.on_shape,
      [&](const geometry::ShapeRecord&, const geometry::Mesh& mesh, RenderedShapeReport& report) {
        Stopwatch clock;
        report.faces = static_cast<long>(mesh.F.rows());
        std::vector<cv::Mat> views;
        for (const Camera& camera : options.cameras) views.push_back(render_view(mesh, camera));
        report.render_seconds = clock.lap();
        geometry::write_atomically(options.out / report.name, [&](const fs::path& partial) {
          fs::create_directories(partial);
          for (size_t k = 0; k < views.size(); ++k) {
            cv::Mat rgba;
            cv::cvtColor(views[k], rgba, cv::COLOR_BGRA2RGBA);
            geometry::write_png_rgba(partial / view_file_name(k, views.size()), rgba);
          }
        });
        report.write_seconds = clock.lap();
      });
}

}  // namespace auvnet::texture
