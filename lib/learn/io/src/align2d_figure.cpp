#include "auvnet/learn/io/align2d_figure.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>
#include <fstream>
#include <string>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/error.h"
#include "auvnet/learn/error.h"
#include "text_file.h"

namespace auvnet::learn::align2d {

namespace {

constexpr int kGap = 2;
constexpr int kLabel = 34;  // the left strip with the row letters

// values [side * side] in [0, 1] -> an 8-bit side x side image.
cv::Mat to_gray(const torch::Tensor& values, int side) {
  const torch::Tensor bytes = (values.clamp(0, 1) * 255).round().to(torch::kUInt8).reshape({side, side}).contiguous();
  return cv::Mat(side, side, CV_8U, bytes.data_ptr()).clone();
}

torch::Tensor stretched(const torch::Tensor& values) {  // to [0, 1], for basis images of any range
  const torch::Tensor lo = values.min(), hi = values.max();
  return (values - lo) / (hi - lo).clamp_min(1e-12);
}

std::string figure_png_bytes(const cv::Mat& image, const std::filesystem::path& file) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw LearnError(file.string() + ": cannot encode the image as PNG");
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace

UvWindow fit_window(const torch::Tensor& uv, const torch::Tensor& canonical) {
  const torch::Tensor m = uv.to(torch::kFloat64).mean(0), c = canonical.to(torch::kFloat64);
  const torch::Tensor dc = c - c.mean(0), dm = m - m.mean(0);
  const torch::Tensor scale = (dc * dm).sum(0) / dc.square().sum(0).clamp_min(1e-12);
  const torch::Tensor offset = m.mean(0) - scale * c.mean(0);
  UvWindow window;
  window.scale = {scale[0].item<double>(), scale[1].item<double>()};
  window.offset = {offset[0].item<double>(), offset[1].item<double>()};
  if (std::abs(window.scale.x) < 1e-9 || std::abs(window.scale.y) < 1e-9) {
    throw LearnError("align2d figure: the canonical points collapse to a line or a point in UV");
  }
  return window;
}

UvWindow fit_window(AlignNet& net, const FaceSet& faces) {
  torch::NoGradGuard no_grad;
  return fit_window(map_points(net, faces.images, faces.warped_canonical), faces.canonical);
}

torch::Tensor window_uv(const UvWindow& window, int side) {
  const torch::Tensor scale = torch::tensor({window.scale.x, window.scale.y}, torch::kFloat32);
  const torch::Tensor offset = torch::tensor({window.offset.x, window.offset.y}, torch::kFloat32);
  return pixel_centres(side) * scale + offset;
}

cv::Mat splat_texture(AlignNet& net, const FaceSet& faces, int64_t i, const UvWindow& window) {
  const int side = static_cast<int>(faces.images.size(2));
  // Every pixel of the input, its black surround too (the paper samples "points from the input image").
  const torch::Tensor points = pixel_centres(side);
  const torch::Tensor uv = map_points(net, faces.images.slice(0, i, i + 1), points.unsqueeze(0))[0];
  const torch::Tensor gray = faces.images[i].flatten();
  cv::Mat sum = cv::Mat::zeros(side, side, CV_64F), count = cv::Mat::zeros(side, side, CV_64F);
  const auto u = uv.accessor<float, 2>();
  const auto g = gray.accessor<float, 1>();
  for (int64_t k = 0; k < uv.size(0); ++k) {
    const cv::Point2d q{(u[k][0] - window.offset.x) / window.scale.x, (u[k][1] - window.offset.y) / window.scale.y};
    const cv::Point2d texel = to_pixel(q, side);
    const int col = static_cast<int>(std::lround(texel.x)), row = static_cast<int>(std::lround(texel.y));
    if (col < 0 || col >= side || row < 0 || row >= side) continue;
    sum.at<double>(row, col) += g[k];
    count.at<double>(row, col) += 1;
  }
  cv::Mat texture(side, side, CV_8U), missing(side, side, CV_8U);
  for (int r = 0; r < side; ++r) {
    for (int c = 0; c < side; ++c) {
      const double n = count.at<double>(r, c);
      texture.at<uchar>(r, c) = n > 0 ? cv::saturate_cast<uchar>(sum.at<double>(r, c) / n * 255) : 0;
      missing.at<uchar>(r, c) = n > 0 ? 0 : 255;
    }
  }
  cv::Mat filled;
  cv::inpaint(texture, missing, filled, 2, cv::INPAINT_TELEA);
  return filled;
}

void write_figure(AlignNet& net, const FaceSet& faces, const std::vector<int64_t>& shown, const std::filesystem::path& file) {
  torch::NoGradGuard no_grad;
  if (shown.empty()) throw LearnError("align2d figure: no images to show");
  const int side = static_cast<int>(faces.images.size(2));
  const auto columns = static_cast<int>(shown.size());
  const UvWindow window = fit_window(net, faces);
  const torch::Tensor texels = window_uv(window, side);
  const torch::Tensor basis = net->basis(texels);  // [S * S, N]
  const torch::Tensor chosen = faces.images.index_select(0, torch::tensor(shown, torch::kInt64));
  const auto [z, coefficients] = net->encode(chosen);
  const torch::Tensor centres = pixel_centres(side);
  const torch::Tensor reconstructions = net->forward(chosen, centres.unsqueeze(0).expand({columns, -1, -1})).gray;

  const char* labels[] = {"(a)", "(b)", "(c)", "(d)", "(e)"};
  const int rows = 5;
  cv::Mat sheet(rows * (side + kGap) + kGap, kLabel + columns * (side + kGap) + kGap, CV_8U, cv::Scalar(255));
  for (int r = 0; r < rows; ++r) {
    const int top = kGap + r * (side + kGap);
    cv::putText(sheet, labels[r], {3, top + side / 2 + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0), 1, cv::LINE_AA);
    for (int k = 0; k < columns; ++k) {
      cv::Mat cell;
      switch (r) {
        case 0: cell = to_gray(chosen[k].flatten(), side); break;
        case 1: cell = to_gray(reconstructions[k], side); break;
        case 2: cell = to_gray(torch::mv(basis, coefficients[k]), side); break;
        case 3: cell = to_gray(stretched(basis.select(1, k % basis.size(1))), side); break;
        default: cell = splat_texture(net, faces, shown[static_cast<size_t>(k)], window); break;
      }
      cell.copyTo(sheet(cv::Rect(kLabel + kGap + k * (side + kGap), top, side, side)));
    }
  }
  write_text(file, figure_png_bytes(sheet, file));
}

std::string aligned_texture_name(const std::string& face_name) {
  std::string name = face_name;
  for (char& c : name) {
    if (c == '/' || c == '\\') c = '-';
  }
  return name + ".png";
}

std::vector<std::filesystem::path> write_aligned_textures(AlignNet& net, const FaceSet& faces, const UvWindow& window,
                                                          const std::filesystem::path& folder) {
  torch::NoGradGuard no_grad;
  std::vector<std::filesystem::path> files;
  for (const std::string& name : faces.names) files.push_back(folder / aligned_texture_name(name));
  try {
    geometry::write_atomically(folder, [&](const std::filesystem::path& temporary) {
      std::filesystem::create_directory(temporary);
      for (size_t i = 0; i < files.size(); ++i) {
        const std::filesystem::path file = temporary / files[i].filename();
        const std::string bytes = figure_png_bytes(splat_texture(net, faces, static_cast<int64_t>(i), window), file);
        std::ofstream out(file, std::ios::binary);
        out << bytes;
        out.close();
        if (!out) throw geometry::GeometryError(file.string() + ": cannot write (disk full or no permission?)");
      }
    });
  } catch (const geometry::GeometryError& e) {
    throw LearnError(e.what());
  }
  return files;
}

}  // namespace auvnet::learn::align2d
