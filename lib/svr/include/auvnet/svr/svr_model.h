#pragma once
// The trained SVR network (supplementary Sec. 1.4): image encoder and texture decoder trained with
// MSE against the run's shape codes and chart images of every training view, and the implicit
// decoder trained apart with MSE against each shape's occupancy from the run's true codes (as the
// paper does: the run's UV mapper and masker are not retrained; they take the predicted code).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <torch/torch.h>

#include "auvnet/svr/networks.h"
#include "auvnet/svr/training_set.h"

namespace auvnet::svr {

struct SvrTrainOptions {
  int epochs = 60;               // passes over every (shape, view) pair
  int batch = 16;                // views per step; shapes per implicit step (at most the set's)
  double learning_rate = 2e-4;   // Adam, image encoder and texture decoder
  // The implicit decoder learns from the run's true codes, apart from the images, and is cheap
  // next to the image encoder: it takes `implicit_steps` steps of its own per image step, at
  // its own rate.
  double implicit_learning_rate = 1e-3;
  int implicit_steps = 2;
  int points = 2048;             // occupancy samples per shape and implicit step, half near the surface
  std::uint64_t seed = 0;        // weights, batches, points
  torch::Device device = torch::kCPU;
};

struct SvrEpochReport {
  int epoch = 0, epochs = 0;  // 1-based
  double code_loss = 0, texture_loss = 0, occupancy_loss = 0;  // the epoch's mean MSEs
  double seconds = 0;
};

struct SvrPrediction {
  Eigen::VectorXf code;         // the shape code, for the run's masker and UV mapper
  std::vector<cv::Mat> charts;  // per chart chart_size^2 CV_8UC4 RGBA, row 0 at the top (v = 1)
};

class SvrModel {
 public:
  // Trains on `set`; layout.charts and layout.shape_code are taken from the set, the image and
  // chart sizes must be the set's. Throws SvrError for unusable options or when a loss stops
  // being finite.
  static SvrModel train(const SvrTrainingSet& set, SvrLayout layout, const SvrTrainOptions& options,
                        const std::function<void(const SvrEpochReport&)>& on_epoch = {});
  // Reads a file written by save() (its checksums are verified) onto the CPU. Throws SvrError
  // naming the file when it is missing, damaged or not an SVR model.
  static SvrModel load(const std::filesystem::path& file);
  // Written whole under a temporary name, then renamed. Throws SvrError naming the file.
  void save(const std::filesystem::path& file) const;

  SvrModel(SvrModel&&) noexcept;
  SvrModel& operator=(SvrModel&&) noexcept;
  ~SvrModel();

  const SvrLayout& layout() const;
  const std::vector<std::string>& shapes() const;  // the shapes it was trained on

  // image [3, S, S] in [0, 1] (input_image.h) -> its shape code and chart images.
  SvrPrediction predict(const torch::Tensor& image) const;
  // The occupancy of the shape with code `code` at the centres of a resolution^3 grid of voxels
  // over the unit cube, [x][y][z] row-major (geometry/isosurface.h's input; level 0.5).
  std::vector<float> occupancy(const Eigen::VectorXf& code, int resolution) const;

 private:
  struct Networks;
  explicit SvrModel(std::unique_ptr<Networks> networks);
  std::unique_ptr<Networks> networks_;
};

}  // namespace auvnet::svr
