#pragma once
// auv-svr eval (paper Sec. 5.4, Table 4): single-view reconstruction measured on shapes the SVR
// network was not trained on. For each chosen input view of each shape, the textured prediction
// is rendered through every camera of the views folder and compared with the shape's true view:
// SSIM and feature-L1 (features.h's fixed random CNN standing in for the Inception features no
// one can download here) of the images laid over white, silhouette IoU; Chamfer distance of the
// predicted surface to the true one. The baseline puts the texture of the training shape whose
// view looks most like the input (nearest by the same features, among the training views from
// the same camera) on the predicted mesh, so that it differs from the prediction in texture only.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "auvnet/texture/chart_texture.h"

namespace auvnet::svr {

struct SvrEvalOptions {
  std::filesystem::path run, model, views, exports;  // as auv-svr train was given them
  // The measured shapes; empty: every shape of the run's dataset the model was not trained on.
  std::vector<std::string> shapes;
  std::vector<int> inputs = {1, 15};  // the cameras whose views are the inputs
  int resolution = 64;                // of the predicted occupancy grid
  int chamfer_points = 10000;         // sampled on each surface
  std::uint64_t seed = 0;             // the surface samples
  texture::TextureOptions texture;    // fold-free charts (the size is the model's chart size)
  int threads = 0;                    // LibTorch's intra-op threads; 0: leave as is
};

struct SvrViewScore {
  double ssim = 0, feature_l1 = 0, silhouette_iou = 0;
};

struct SvrCase {  // one input view of one shape
  std::string name;
  int input = 0;         // the input's camera
  std::string nearest;   // the baseline's training shape
  SvrViewScore same, other;                    // the prediction: from the input's camera; mean over the others
  SvrViewScore baseline_same, baseline_other;  // the baseline, alike
  double chamfer = 0;  // eval/view_metrics.h's chamfer_distance, unit-cube units; infinite for an empty prediction
  std::vector<cv::Mat> sheet;  // BGRA: the input, then the prediction and the truth from two other cameras
};

// Throws SvrError naming what cannot be used (as auv-svr train and predict do), or for no shape
// to measure. `message` gets one line per case.
std::vector<SvrCase> evaluate_svr(const SvrEvalOptions& options, const std::function<void(const std::string&)>& message);

// The figures as a Markdown table: means over the cases, prediction and baseline side by side.
std::string svr_markdown(const std::vector<SvrCase>& cases);

// One row per case: input | prediction, truth from a second camera | prediction, truth from a
// third, each cell `cell` pixels, over white. CV_8UC3 BGR.
cv::Mat svr_sheet(const std::vector<SvrCase>& cases, int cell);

}  // namespace auvnet::svr
