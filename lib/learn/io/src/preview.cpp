#include "auvnet/learn/io/preview.h"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "text_file.h"

namespace fs = std::filesystem;

namespace auvnet::learn {

namespace {

constexpr int64_t kShownPoints = 20000;
constexpr int kGap = 2;

struct ShapeView {
  ShapeCode code;
  torch::Tensor uv, chart, colors;  // of the shown points: [S, 2], [S], [S, 3]
};

// A [G*G, 3] tensor in [0, 1] as a G x G BGR image, row 0 at the top of the UV window.
cv::Mat to_image(const torch::Tensor& rgb, int cell) {
  const torch::Tensor bytes = (rgb.clamp(0, 1) * 255).round().to(torch::kUInt8).reshape({cell, cell, 3}).contiguous();
  cv::Mat image(cell, cell, CV_8UC3, bytes.data_ptr());
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

cv::Mat scatter(const ShapeView& view, int64_t chart, const torch::Tensor& lo, double span, int cell) {
  cv::Mat image(cell, cell, CV_8UC3, cv::Scalar(40, 40, 40));
  const torch::Tensor mine = (view.chart == chart).nonzero().flatten();
  const torch::Tensor pixel = ((view.uv.index_select(0, mine) - lo) / span * (cell - 1)).round().to(torch::kInt64);
  const torch::Tensor colors = (view.colors.index_select(0, mine).clamp(0, 1) * 255).to(torch::kUInt8);
  const auto p = pixel.accessor<int64_t, 2>();
  const auto c = colors.accessor<uint8_t, 2>();
  for (int64_t i = 0; i < pixel.size(0); ++i) {
    const int64_t col = p[i][0], row = cell - 1 - p[i][1];
    if (col >= 0 && col < cell && row >= 0 && row < cell) image.at<cv::Vec3b>(static_cast<int>(row), static_cast<int>(col)) = {c[i][2], c[i][1], c[i][0]};
  }
  return image;
}

void write_png(const fs::path& file, const cv::Mat& image) {
  std::vector<uchar> bytes;
  cv::imencode(".png", image, bytes);
  write_text(file, std::string(bytes.begin(), bytes.end()));
}

}  // namespace

void write_previews(AuvNet& model, const std::vector<TrainingShape>& shapes, const fs::path& folder, int epoch, int cell) {
  torch::NoGradGuard no_grad;
  std::vector<ShapeView> views;
  for (const TrainingShape& shape : shapes) {
    const int64_t n = std::min(kShownPoints, shape.size());
    ShapeView view;
    view.code = model->encode(shape.voxels);
    const AuvNetOutput out = model->forward(view.code, shape.points.slice(0, 0, n), shape.normals.slice(0, 0, n));
    view.uv = out.uv.to(torch::kCPU);
    view.chart = out.masks.argmax(1).to(torch::kCPU);
    view.colors = shape.colors.slice(0, 0, n).to(torch::kCPU);
    views.push_back(view);
  }
  // One square UV window for every panel, around the span of all shown points (on the CPU, like
  // the views).
  torch::Tensor all = views[0].uv;
  for (size_t i = 1; i < views.size(); ++i) all = torch::cat({all, views[i].uv});
  const torch::Tensor lo_all = std::get<0>(all.min(0)), hi_all = std::get<0>(all.max(0));
  const double span = std::max(1e-6, (hi_all - lo_all).max().item<double>() * 1.05);
  const torch::Tensor lo = (lo_all + hi_all) / 2 - span / 2;

  const torch::Device device = shapes[0].points.device();
  const torch::Tensor steps = torch::linspace(0, span, cell);
  const auto grid = torch::meshgrid({steps.flip(0), steps}, "ij");  // row 0 = top = high v
  const torch::Tensor grid_uv = torch::stack({grid[1].flatten(), grid[0].flatten()}, 1).add(lo).to(device);

  fs::create_directories(folder);
  const int columns = static_cast<int>(views.size());
  for (int k = 0; k < model->options.charts(); ++k) {
    cv::Mat sheet(4 * cell + 3 * kGap, columns * cell + (columns - 1) * kGap, CV_8UC3, cv::Scalar(255, 255, 255));
    for (int c = 0; c < columns; ++c) {
      const torch::Tensor painted =
          model->render_chart(k, grid_uv, views[static_cast<size_t>(c)].code).to(torch::kCPU);
      const cv::Mat panels[4] = {to_image(painted.slice(1, 0, 3), cell), to_image(painted.slice(1, 3, 6), cell),
                                 to_image(painted.slice(1, 6, 9), cell), scatter(views[static_cast<size_t>(c)], k, lo, span, cell)};
      for (int r = 0; r < 4; ++r) panels[r].copyTo(sheet(cv::Rect(c * (cell + kGap), r * (cell + kGap), cell, cell)));
    }
    char name[64];
    std::snprintf(name, sizeof name, "epoch-%04d-chart-%d.png", epoch, k);
    write_png(folder / name, sheet);
  }
}

}  // namespace auvnet::learn
