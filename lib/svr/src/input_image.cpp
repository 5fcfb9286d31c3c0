#include "auvnet/svr/input_image.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "auvnet/svr/error.h"

namespace auvnet::svr {

torch::Tensor input_image(const cv::Mat& image, int size, const std::string& what) {
  if (image.empty()) throw SvrError(what + ": an empty image");
  if (image.depth() != CV_8U && image.depth() != CV_16U) {
    throw SvrError(what + ": not an 8- or 16-bit image (OpenCV depth " + std::to_string(image.depth()) + ")");
  }
  cv::Mat unit;  // float, [0, 1]
  image.convertTo(unit, CV_32F, image.depth() == CV_8U ? 1.0 / 255.0 : 1.0 / 65535.0);
  cv::Mat bgr, alpha;
  switch (unit.channels()) {
    case 1: cv::cvtColor(unit, bgr, cv::COLOR_GRAY2BGR); break;
    case 2: {
      std::vector<cv::Mat> planes;
      cv::split(unit, planes);
      cv::cvtColor(planes[0], bgr, cv::COLOR_GRAY2BGR);
      alpha = planes[1];
      break;
    }
    case 3: bgr = unit; break;
    case 4: cv::cvtColor(unit, bgr, cv::COLOR_BGRA2BGR); cv::extractChannel(unit, alpha, 3); break;
    default: throw SvrError(what + ": an image of " + std::to_string(unit.channels()) + " channels");
  }
  if (!alpha.empty()) {  // over white: c * a + (1 - a)
    cv::Mat a3;
    cv::cvtColor(alpha, a3, cv::COLOR_GRAY2BGR);
    bgr = bgr.mul(a3) + (cv::Scalar::all(1.0) - a3);
  }
  const int side = std::max(bgr.rows, bgr.cols);
  cv::Mat square;
  cv::copyMakeBorder(bgr, square, (side - bgr.rows) / 2, side - bgr.rows - (side - bgr.rows) / 2, (side - bgr.cols) / 2,
                     side - bgr.cols - (side - bgr.cols) / 2, cv::BORDER_CONSTANT, cv::Scalar::all(1.0));
  cv::Mat resized;
  cv::resize(square, resized, cv::Size(size, size), 0, 0, side > size ? cv::INTER_AREA : cv::INTER_LINEAR);
  cv::Mat rgb;
  cv::cvtColor(resized, rgb, cv::COLOR_BGR2RGB);
  return torch::from_blob(rgb.data, {size, size, 3}, torch::kFloat32).permute({2, 0, 1}).clamp(0.0, 1.0).contiguous();
}

torch::Tensor read_input_image(const std::filesystem::path& file, int size) {
  // Checked first: OpenCV would also print a warning of its own for a missing file.
  if (!std::filesystem::is_regular_file(file)) throw SvrError(file.string() + ": no such file");
  cv::Mat image;
  try {
    image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw SvrError(file.string() + ": cannot read the image (" + e.what() + ")");
  }
  if (image.empty()) throw SvrError(file.string() + ": not an image OpenCV can read");
  return input_image(image, size, file.string());
}

}  // namespace auvnet::svr
