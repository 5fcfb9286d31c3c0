#pragma once
// Aligned textures as the generative models see them (the paper's Sec. 4.3): one image per shape,
// its chart images stitched into one (2 charts side by side, 3 or 4 in quadrants: the atlas grid
// of auv-export), each chart resized to `chart_size` and blurred with a Gaussian (sigma 1 in the
// paper), RGB in [0, 1]. Samples are split back into chart images along the same grid.
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <torch/torch.h>

namespace auvnet::synth {

struct TextureSet {
  std::vector<std::string> names;  // one per image
  torch::Tensor images;            // [N, 3, H, W] float32 in [0, 1]
  int charts = 1;                  // charts per image (1 for plain images such as aligned faces)
  int chart_size = 0;              // side of one chart in `images`, pixels
};

// The chart images (chart-K.png) of every shape exported into `exports` (auv-export --out).
// Throws SynthError naming the folder or file when it holds no export, when shapes have different
// chart counts, or an image cannot be read.
TextureSet read_exported_textures(const std::filesystem::path& exports, int chart_size, double blur_sigma);

// Every PNG image of `folder` (sorted by name) as one single-chart texture, resized to `size`
// square: auv-align2d's aligned faces. Throws SynthError as above.
TextureSet read_image_folder(const std::filesystem::path& folder, int size, double blur_sigma);

// One texture [3, H, W] of a set with `charts` charts of side `chart_size` cut into its chart
// images, CV_8UC3 BGR (ready for cv::imwrite), in chart order.
std::vector<cv::Mat> split_charts(const torch::Tensor& image, int charts, int chart_size);

// One texture [3, H, W] in [0, 1] as a CV_8UC3 BGR image.
cv::Mat to_bgr_image(const torch::Tensor& image);

}  // namespace auvnet::synth
