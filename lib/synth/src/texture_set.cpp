#include "auvnet/synth/texture_set.h"

#include <algorithm>
#include <cctype>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "auvnet/synth/error.h"
#include "auvnet/texture/atlas_grid.h"
#include "auvnet/texture/transfer.h"

namespace auvnet::synth {

namespace fs = std::filesystem;

namespace {

void texture_set_check_options(int size, double blur_sigma) {
  if (size < 8) throw SynthError("a texture side of " + std::to_string(size) + " px is too small (at least 8)");
  if (blur_sigma < 0) throw SynthError("the blur sigma must not be negative (" + std::to_string(blur_sigma) + ")");
}

// One image file as the models see it: RGB float in [0, 1], `size` square, blurred. Alpha is
// dropped: auv-export inpaints the colours beyond the surface, so they are meaningful as they are.
cv::Mat texture_set_read_chart(const fs::path& file, int size, double blur_sigma) {
  const cv::Mat bgr = cv::imread(file.string(), cv::IMREAD_COLOR);  // grey becomes BGR, 16-bit 8-bit
  if (bgr.empty()) throw SynthError(file.string() + ": not a readable image");
  cv::Mat image;
  bgr.convertTo(image, CV_32FC3, 1.0 / 255.0);
  // Resizing in float avoids a second rounding; the same size is left untouched so that
  // unblurred textures read back exactly.
  if (image.rows != size || image.cols != size) cv::resize(image, image, cv::Size(size, size), 0, 0, cv::INTER_AREA);
  // Each chart on its own, before stitching: its neighbour in the atlas is another part of the
  // surface, whose colours must not bleed in.
  if (blur_sigma > 0) cv::GaussianBlur(image, image, cv::Size(0, 0), blur_sigma);
  cv::cvtColor(image, image, cv::COLOR_BGR2RGB);
  return image;
}

// An RGB CV_32FC3 image as a [3, H, W] tensor (owning its memory).
torch::Tensor texture_set_tensor(const cv::Mat& rgb) {
  const cv::Mat contiguous = rgb.isContinuous() ? rgb : rgb.clone();
  return torch::from_blob(contiguous.data, {contiguous.rows, contiguous.cols, 3}, torch::kFloat32)
      .permute({2, 0, 1})
      .clone();
}

// chart-0.png, chart-1.png, ... of one exported shape, up to the first missing one.
int texture_set_chart_count(const fs::path& shape_folder) {
  int charts = 0;
  while (fs::exists(shape_folder / ("chart-" + std::to_string(charts) + ".png"))) ++charts;
  return charts;
}

bool texture_set_is_png(const fs::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".png";
}

}  // namespace

TextureSet read_exported_textures(const fs::path& exports, int chart_size, double blur_sigma) {
  texture_set_check_options(chart_size, blur_sigma);
  if (!fs::is_directory(exports)) throw SynthError(exports.string() + ": no such folder of exported shapes");
  TextureSet set;
  set.names = texture::exported_shapes(exports);
  if (set.names.empty()) {
    throw SynthError(exports.string() + ": no exported shape here (no sub-folder with a model.obj; the output of auv-export?)");
  }
  set.charts = texture_set_chart_count(exports / set.names[0]);
  if (set.charts == 0) throw SynthError((exports / set.names[0]).string() + ": no chart-0.png");
  for (const std::string& name : set.names) {
    const int charts = texture_set_chart_count(exports / name);
    if (charts != set.charts) {
      throw SynthError(exports.string() + ": the shapes have different chart counts (" + set.names[0] + ": " +
                       std::to_string(set.charts) + ", " + name + ": " + std::to_string(charts) +
                       "); export all of them from one run");
    }
  }
  set.chart_size = chart_size;
  const texture::AtlasGrid grid = texture::atlas_grid(set.charts);
  set.images = torch::empty({static_cast<int64_t>(set.names.size()), 3, grid.rows * chart_size, grid.columns * chart_size});
  for (size_t i = 0; i < set.names.size(); ++i) {
    std::vector<cv::Mat> charts;
    for (int k = 0; k < set.charts; ++k) {
      charts.push_back(texture_set_read_chart(exports / set.names[i] / ("chart-" + std::to_string(k) + ".png"),
                                              chart_size, blur_sigma));
    }
    set.images[static_cast<int64_t>(i)].copy_(texture_set_tensor(texture::compose_atlas(charts, grid)));
  }
  return set;
}

TextureSet read_image_folder(const fs::path& folder, int size, double blur_sigma) {
  texture_set_check_options(size, blur_sigma);
  if (!fs::is_directory(folder)) throw SynthError(folder.string() + ": no such folder of images");
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && texture_set_is_png(entry.path())) files.push_back(entry.path());
  }
  if (files.empty()) throw SynthError(folder.string() + ": no PNG image here");
  std::sort(files.begin(), files.end());
  TextureSet set;
  set.charts = 1;
  set.chart_size = size;
  set.images = torch::empty({static_cast<int64_t>(files.size()), 3, size, size});
  for (size_t i = 0; i < files.size(); ++i) {
    set.names.push_back(files[i].stem().string());
    set.images[static_cast<int64_t>(i)].copy_(texture_set_tensor(texture_set_read_chart(files[i], size, blur_sigma)));
  }
  return set;
}

std::vector<cv::Mat> split_charts(const torch::Tensor& image, int charts, int chart_size) {
  if (charts < 1 || chart_size < 1) {
    throw SynthError("split_charts: " + std::to_string(charts) + " charts of " + std::to_string(chart_size) + " px");
  }
  const texture::AtlasGrid grid = texture::atlas_grid(charts);
  const int64_t height = grid.rows * chart_size, width = grid.columns * chart_size;
  if (image.dim() != 3 || image.size(0) != 3 || image.size(1) != height || image.size(2) != width) {
    throw SynthError("split_charts: a texture of shape " + c10::str(image.sizes()) + " does not hold " +
                     std::to_string(charts) + " charts of " + std::to_string(chart_size) + " px (expected [3, " +
                     std::to_string(height) + ", " + std::to_string(width) + "])");
  }
  const cv::Mat atlas = to_bgr_image(image);
  std::vector<cv::Mat> images;
  for (int k = 0; k < charts; ++k) {
    images.push_back(atlas(cv::Rect(grid.column(k) * chart_size, grid.row(k) * chart_size, chart_size, chart_size)).clone());
  }
  return images;
}

cv::Mat to_bgr_image(const torch::Tensor& image) {
  if (image.dim() != 3 || image.size(0) != 3) {
    throw SynthError("to_bgr_image: a texture of shape " + c10::str(image.sizes()) + " is not [3, H, W]");
  }
  const torch::Tensor rgb = image.detach()
                                .to(torch::kCPU, torch::kFloat32)
                                .clamp(0, 1)
                                .mul(255)
                                .round()
                                .to(torch::kUInt8)
                                .permute({1, 2, 0})
                                .contiguous();
  cv::Mat bgr;
  cv::cvtColor(cv::Mat(static_cast<int>(rgb.size(0)), static_cast<int>(rgb.size(1)), CV_8UC3, rgb.data_ptr()), bgr,
               cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace auvnet::synth
