#include "auvnet/svr/training_set.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "auvnet/common/names.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/voxelize.h"
#include "auvnet/svr/error.h"
#include "auvnet/svr/input_image.h"
#include "auvnet/texture/aligned_shape.h"
#include "auvnet/texture/surface_mapper.h"
#include "auvnet/texture/training_views.h"
#include "lower_errors.h"

namespace fs = std::filesystem;

namespace auvnet::svr {
namespace {

std::vector<std::string> chosen_shapes(const std::vector<geometry::ManifestEntry>& entries,
                                       const TrainingSetOptions& options, const fs::path& dataset) {
  std::vector<std::string> all;
  for (const geometry::ManifestEntry& entry : entries) all.push_back(entry.name);
  for (const auto* list : {&options.shapes, &options.exclude}) {
    const std::string problem = unknown_name_message(*list, all, "shape", "the shapes of " + dataset.string());
    if (!problem.empty()) throw SvrError(problem);
  }
  std::vector<std::string> names;
  for (const std::string& name : options.shapes.empty() ? all : options.shapes) {
    if (std::find(options.exclude.begin(), options.exclude.end(), name) == options.exclude.end()) names.push_back(name);
  }
  if (names.empty()) throw SvrError("no shapes left to train on (all of them excluded)");
  return names;
}

// Chart K's image as [4, size, size] RGBA in [0, 1].
torch::Tensor chart_target(const fs::path& file, int size) {
  cv::Mat rgba = read_chart_image(file, size);
  return torch::from_blob(rgba.data, {size, size, 4}, torch::kUInt8).permute({2, 0, 1}).to(torch::kFloat32) / 255.0;
}

torch::Tensor grid_tensor(const std::vector<std::uint8_t>& values, int resolution) {
  return torch::from_blob(const_cast<std::uint8_t*>(values.data()), {resolution, resolution, resolution}, torch::kUInt8)
      .clone();
}

}  // namespace

cv::Mat read_chart_image(const fs::path& file, int size) {
  cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw SvrError(file.string() + ": cannot read the chart image");
  if (image.depth() != CV_8U || (image.channels() != 3 && image.channels() != 4)) {
    throw SvrError(file.string() + ": not an 8-bit RGB or RGBA chart image (as auv-export writes)");
  }
  cv::Mat rgba, resized;
  cv::cvtColor(image, rgba, image.channels() == 4 ? cv::COLOR_BGRA2RGBA : cv::COLOR_BGR2RGBA);
  cv::resize(rgba, resized, cv::Size(size, size), 0, 0, rgba.rows > size ? cv::INTER_AREA : cv::INTER_LINEAR);
  return resized;
}

SvrTrainingSet read_training_set(const TrainingSetOptions& options,
                                 const std::function<void(const std::string&)>& message) {
  return rethrown_as_svr_error([&] {
    const texture::SurfaceMapper mapper(options.run, options.threads);
    const fs::path dataset = mapper.dataset();
    const std::vector<texture::Camera> cameras = texture::read_training_cameras(options.views);
    SvrTrainingSet set;
    set.names = chosen_shapes(geometry::read_manifest(dataset), options, dataset);
    set.charts = mapper.charts();
    set.views = static_cast<int>(cameras.size());
    // Every file is checked to be there before the long reading starts.
    for (const std::string& name : set.names) {
      for (size_t k = 0; k < cameras.size(); ++k) {
        const fs::path view = options.views / name / texture::view_file_name(k, cameras.size());
        if (!fs::is_regular_file(view)) throw SvrError(view.string() + ": no such view (render it with auv-svr render)");
      }
      for (int k = 0; k < set.charts; ++k) {
        const fs::path chart = options.exports / name / texture::chart_image_name(k);
        if (!fs::is_regular_file(chart)) {
          throw SvrError(chart.string() + ": no such chart image (export the run's shapes with auv-export)");
        }
      }
    }
    std::vector<torch::Tensor> images, codes, textures, solids, surfaces;
    for (size_t i = 0; i < set.names.size(); ++i) {
      const std::string& name = set.names[i];
      const geometry::ShapeRecord record = geometry::read_shape(geometry::shape_file(dataset, name));
      const Eigen::VectorXf code = mapper.code(record.voxels);
      codes.push_back(torch::from_blob(const_cast<float*>(code.data()), {code.size()}).clone());
      const int r = record.voxels.resolution;
      solids.push_back(grid_tensor(geometry::solid_occupancy(record.voxels), r));
      std::vector<std::uint8_t> surface(static_cast<size_t>(r) * r * r);
      for (size_t v = 0; v < surface.size(); ++v) surface[v] = record.voxels.values[v * geometry::VoxelGrid::kChannels] > 0.5f;
      surfaces.push_back(grid_tensor(surface, r));
      std::vector<torch::Tensor> views;
      for (size_t k = 0; k < cameras.size(); ++k) {
        const torch::Tensor view = read_input_image(options.views / name / texture::view_file_name(k, cameras.size()),
                                                    options.image_size);
        views.push_back((view * 255.0).round().to(torch::kUInt8));
      }
      images.push_back(torch::stack(views));
      std::vector<torch::Tensor> charts;
      for (int k = 0; k < set.charts; ++k) {
        charts.push_back(chart_target(options.exports / name / texture::chart_image_name(k), options.chart_size));
      }
      textures.push_back(torch::cat(charts));
      if (message) {
        message(std::to_string(i + 1) + "/" + std::to_string(set.names.size()) + " " + name + ": " +
                std::to_string(cameras.size()) + " views, " + std::to_string(set.charts) + " chart images");
      }
    }
    set.images = torch::stack(images);
    set.codes = torch::stack(codes);
    set.textures = torch::stack(textures);
    set.solids = torch::stack(solids);
    set.surface = torch::stack(surfaces);
    return set;
  });
}

}  // namespace auvnet::svr
