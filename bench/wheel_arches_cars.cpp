// The wheel arches found on the shared VDrift cars (the cars-wheels prior, issue 16) against the
// wheel centres their parts.json gives: per car, found or not, and the error along the car and in
// height in per cent of the car's length; then how many were found and the median and largest
// errors. Prints a Markdown table for docs/results.md.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "auvnet/geometry/frame.h"
#include "auvnet/geometry/import.h"
#include "auvnet/geometry/sample.h"
#include "median.h"
#include "wheel_arches.h"

namespace geo = auvnet::geometry;

int main(int argc, char** argv) {
  CLI::App app{"Finds the wheel arches of every shared VDrift car and compares them with parts.json."};
  std::filesystem::path cars = "../shared/data/cars-vdrift";
  int points = 100000;
  app.add_option("--cars", cars, "folder of car folders (model.obj, parts.json), game axes z up, y forward")->check(CLI::ExistingDirectory);
  app.add_option("--points", points, "points sampled per car (auv-preprocess's default)")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  const geo::Frame source = geo::make_frame("+z", "+y"), target = geo::make_frame("+y", "+x");
  std::vector<double> along, up;
  int count = 0;
  std::printf("| car | found | error along (%% of length) | error in height |\n|---|---|---|---|\n");
  std::vector<std::filesystem::path> folders;
  for (const auto& entry : std::filesystem::directory_iterator(cars))
    if (std::filesystem::exists(entry.path() / "parts.json")) folders.push_back(entry.path());
  std::sort(folders.begin(), folders.end());
  for (const auto& folder : folders) {
    ++count;
    geo::Mesh mesh = geo::load_mesh(folder / "model.obj");
    const Eigen::Matrix4d transform = geo::unit_cube_transform(mesh, source, target);
    geo::transform_mesh(mesh, transform);
    const geo::PointCloud cloud = geo::sample_surface(mesh, points, 0);
    const auto arches = geo::find_wheel_arches(cloud);
    const std::string name = folder.filename().string();
    if (!arches) {
      std::printf("| %s | no | | |\n", name.c_str());
      continue;
    }
    // The true centres in the same box-scaled frame ([-1, 1] per axis), one per axle.
    const Eigen::RowVector3f lo = cloud.points.colwise().minCoeff(), hi = cloud.points.colwise().maxCoeff();
    const nlohmann::json parts = nlohmann::json::parse(std::ifstream(folder / "parts.json"));
    double rear = 0, front = 0, height = 0;
    for (const auto& c : parts["wheel_centres"]) {
      const Eigen::Vector4d p = transform * Eigen::Vector4d(c[0], c[1], c[2], 1.0);
      const double x = 2.0 * (p.x() - lo.x()) / (hi.x() - lo.x()) - 1.0;
      (x < 0 ? rear : front) += x / 2;
      height += (2.0 * (p.y() - lo.y()) / (hi.y() - lo.y()) - 1.0) / 4;
    }
    // Box-scaled units to per cent of the length: along the car 2 units are the length; up, 2 units
    // are the height, height / length of the length.
    const double aspect = (hi.y() - lo.y()) / (hi.x() - lo.x());
    const double e_along = 50.0 * std::max(std::abs(arches->rear_x - rear), std::abs(arches->front_x - front));
    const double e_up = 50.0 * aspect * std::abs(arches->centre_y - height);
    along.push_back(e_along);
    up.push_back(e_up);
    std::printf("| %s | yes | %.2f | %.2f |\n", name.c_str(), e_along, e_up);
  }
  const double worst = along.empty() ? 0.0 : *std::max_element(along.begin(), along.end());
  std::printf("\nfound on %zu of %d cars; error along the car (the worse axle): median %.2f %%, largest %.2f %%; "
              "height: median %.2f %% of the length\n",
              along.size(), count, auvnet::bench::median(along), worst, auvnet::bench::median(up));
}
