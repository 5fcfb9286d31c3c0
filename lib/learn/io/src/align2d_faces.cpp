#include "auvnet/learn/io/align2d_faces.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "auvnet/common/random.h"
#include "auvnet/learn/error.h"

namespace fs = std::filesystem;

namespace auvnet::learn::align2d {

namespace {

// The number in "s12" (prefix "s") or "7.pgm" (suffix ".pgm"), or -1 when the name is not of that form.
long numbered(const std::string& name, const std::string& prefix, const std::string& suffix) {
  if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return -1;
  }
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return -1;
  }
  return std::stol(digits);
}

// The entries of `folder` named prefix<n>suffix, by n.
std::vector<fs::path> numbered_entries(const fs::path& folder, const std::string& prefix, const std::string& suffix,
                                       bool directories) {
  std::vector<std::pair<long, fs::path>> found;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    if (entry.is_directory() != directories) continue;
    const long n = numbered(entry.path().filename().string(), prefix, suffix);
    if (n >= 0) found.emplace_back(n, entry.path());
  }
  if (error) throw LearnError(folder.string() + ": cannot list the folder (" + error.message() + ")");
  std::sort(found.begin(), found.end());
  std::vector<fs::path> paths;
  for (auto& [n, path] : found) paths.push_back(path);
  return paths;
}

torch::Tensor to_tensor(const cv::Mat& image) {  // CV_32F S x S -> [1, S, S]
  return torch::from_blob(image.data, {1, image.rows, image.cols}, torch::kFloat32).clone();
}

}  // namespace

cv::Point2d to_normalised(const cv::Point2d& pixel, int side) {
  return {(pixel.x + 0.5) * 2 / side - 1, (pixel.y + 0.5) * 2 / side - 1};
}

cv::Point2d to_pixel(const cv::Point2d& normalised, int side) {
  return {(normalised.x + 1) * side / 2 - 0.5, (normalised.y + 1) * side / 2 - 0.5};
}

std::vector<fs::path> face_files(const fs::path& folder) {
  if (!fs::is_directory(folder)) throw LearnError(folder.string() + ": no such folder");
  std::vector<fs::path> files;
  for (const fs::path& subject : numbered_entries(folder, "s", "", true)) {
    for (fs::path& file : numbered_entries(subject, "", ".pgm", false)) files.push_back(std::move(file));
  }
  if (files.empty()) throw LearnError(folder.string() + ": no photographs (expected s<k>/<n>.pgm)");
  return files;
}

FaceSet load_faces(const fs::path& folder, const FaceSetOptions& options) {
  const int side = options.side;
  if (side < 8 || !(options.face_height > 0 && options.face_height <= 1) || options.grid < 2 ||
      !(options.inset >= 0 && options.inset < 0.5) || options.limit < 0) {
    throw LearnError("faces: need a side of at least 8, a face height in (0, 1], a grid of at least 2 and an inset "
                     "in [0, 0.5)");
  }
  std::vector<fs::path> files = face_files(folder);
  if (options.limit > 0 && static_cast<size_t>(options.limit) < files.size()) files.resize(static_cast<size_t>(options.limit));

  FaceSet set;
  std::vector<torch::Tensor> images;
  cv::Size photo_size;
  for (const fs::path& file : files) {
    const cv::Mat photo = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
    if (photo.empty()) throw LearnError(file.string() + ": cannot read the image");
    // Every photograph gets the size and place of the first one, so the face region is one rectangle.
    if (photo_size.empty()) {
      const int h = std::max(2, static_cast<int>(std::lround(options.face_height * side)));
      const int w = std::min(side, std::max(2, static_cast<int>(std::lround(static_cast<double>(h) * photo.cols / photo.rows))));
      photo_size = {w, h};
      set.photo = cv::Rect2d((side - w) / 2, (side - h) / 2, w - 1, h - 1);
    }
    const cv::Rect place(static_cast<int>(set.photo.x), static_cast<int>(set.photo.y), photo_size.width, photo_size.height);
    cv::Mat canvas = cv::Mat::zeros(side, side, CV_32F);
    cv::Mat scaled;
    cv::resize(photo, scaled, photo_size, 0, 0, cv::INTER_AREA);
    scaled.convertTo(canvas(place), CV_32F, 1.0 / 255);

    const std::string name = file.parent_path().filename().string() + "/" + file.stem().string();
    const Warp warp = random_warp(side, options.jitter, derive_seed(options.seed, name));
    cv::Mat warped;
    cv::warpPerspective(canvas, warped, warp.h, {side, side}, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    images.push_back(to_tensor(warped));
    set.names.push_back(name);
    set.warps.push_back(warp);
  }
  set.images = torch::stack(images);

  // The canonical points: a grid over the photograph less the inset, on the unwarped canvas.
  const int g = options.grid;
  std::vector<cv::Point2d> canonical;
  for (int r = 0; r < g; ++r) {
    for (int c = 0; c < g; ++c) {
      const double fx = options.inset + (1 - 2 * options.inset) * c / (g - 1);
      const double fy = options.inset + (1 - 2 * options.inset) * r / (g - 1);
      canonical.emplace_back(set.photo.x + fx * set.photo.width, set.photo.y + fy * set.photo.height);
    }
  }
  const auto count = static_cast<int64_t>(canonical.size());
  set.canonical = torch::empty({count, 2}, torch::kFloat32);
  set.warped_canonical = torch::empty({static_cast<int64_t>(set.warps.size()), count, 2}, torch::kFloat32);
  auto c = set.canonical.accessor<float, 2>();
  auto w = set.warped_canonical.accessor<float, 3>();
  for (int64_t k = 0; k < count; ++k) {
    const cv::Point2d n = to_normalised(canonical[static_cast<size_t>(k)], side);
    c[k][0] = static_cast<float>(n.x), c[k][1] = static_cast<float>(n.y);
    for (size_t i = 0; i < set.warps.size(); ++i) {
      const cv::Point2d m = to_normalised(set.warps[i].apply(canonical[static_cast<size_t>(k)]), side);
      w[static_cast<int64_t>(i)][k][0] = static_cast<float>(m.x), w[static_cast<int64_t>(i)][k][1] = static_cast<float>(m.y);
    }
  }
  return set;
}

}  // namespace auvnet::learn::align2d
