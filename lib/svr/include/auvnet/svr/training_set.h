#pragma once
// What the SVR network learns from (supplementary Sec. 1.4): for each shape of a trained run's
// dataset, its rendered views (auv-svr render), and as targets what the run already knows: the
// shape's code z (the run's encoder on its voxel grid), its aligned chart images (auv-export's
// chart-K.png, RGB + alpha) and its solid occupancy (the dataset's voxel grid, filled).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <torch/torch.h>

namespace auvnet::svr {

struct TrainingSetOptions {
  std::filesystem::path run;      // the trained run (its dataset is read for codes and occupancy)
  std::filesystem::path views;    // auv-svr render --out
  std::filesystem::path exports;  // auv-export --out of the same run
  std::vector<std::string> shapes;   // empty: every shape of the run's dataset ...
  std::vector<std::string> exclude;  // ... but these (held out for measuring)
  int image_size = 128;  // views resized to this (SvrLayout::image_size)
  int chart_size = 64;   // chart images resized to this (SvrLayout::chart_size)
  int threads = 0;       // LibTorch's intra-op threads for the run's encoder; 0: leave as is
};

struct SvrTrainingSet {
  std::vector<std::string> names;  // one per shape
  int charts = 0;
  int views = 0;                   // per shape, in the order of VIEWS/cameras.json
  torch::Tensor images;    // [N, views, 3, S, S] uint8 RGB over white (input_image.h)
  torch::Tensor codes;     // [N, shape_code] float32: the run's z of each shape
  torch::Tensor textures;  // [N, 4 * charts, C, C] float32 in [0, 1]: chart K's RGBA in channels 4K ..
  torch::Tensor solids;    // [N, R, R, R] uint8 [x][y][z]: 1 inside or on the surface (solid_occupancy)
  torch::Tensor surface;   // [N, R, R, R] uint8: the voxels the surface passes through
};

// An exported chart image (auv-export's chart-K.png) as a size x size CV_8UC4 RGBA image, row 0
// at the top (ChartTexture's convention); one without alpha is opaque. Throws SvrError naming the
// file when it cannot be read or is not 8-bit RGB or RGBA.
cv::Mat read_chart_image(const std::filesystem::path& file, int size);

// Throws SvrError naming the run, folder or file that is missing or unusable (a shape without
// views or chart images, an unknown shape name, chart counts that differ from the run's), before
// anything long. `message` gets one line of progress per shape.
SvrTrainingSet read_training_set(const TrainingSetOptions& options,
                                 const std::function<void(const std::string&)>& message = {});

}  // namespace auvnet::svr
