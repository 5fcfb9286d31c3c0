#include "auvnet/geometry/bake.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <opencv2/photo.hpp>
#include <thread>
#include <vector>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/surface_point.h"
#include "triangle_tree.h"

namespace auvnet::geometry {

namespace {

// Which surface point a texel shows: face and barycentric coordinates, and how far (in texels)
// its centre lies outside that face (0 inside).
struct TexelSource {
  int face = -1;
  Eigen::Vector3d bary;
  double outside = INFINITY;
};

// Rasterises every face in texture space; a texel takes the face it lies in, or else the
// nearest face within one texel.
std::vector<TexelSource> texel_sources(const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV,
                                       int size) {
  std::vector<TexelSource> sources(static_cast<size_t>(size) * size);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    // Texel space with v upwards: texel (col, row) has its centre at (col + 0.5, size - row - 0.5).
    Eigen::Vector2d q[3];
    for (int k = 0; k < 3; ++k) q[k] = UV.row(FUV(f, k)).transpose() * size;
    const Eigen::Vector2d e1 = q[1] - q[0], e2 = q[2] - q[0];
    const double det = e1.x() * e2.y() - e1.y() * e2.x();
    if (!(std::abs(det) > 1e-12)) continue;
    const Eigen::Vector2d lo = q[0].cwiseMin(q[1]).cwiseMin(q[2]), hi = q[0].cwiseMax(q[1]).cwiseMax(q[2]);
    const int col0 = std::max(0, static_cast<int>(std::floor(lo.x() - 1.5)));
    const int col1 = std::min(size - 1, static_cast<int>(std::ceil(hi.x() + 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::floor(lo.y() - 1.5)));
    const int y1 = std::min(size - 1, static_cast<int>(std::ceil(hi.y() + 0.5)));
    for (int y = y0; y <= y1; ++y) {
      for (int col = col0; col <= col1; ++col) {
        const Eigen::Vector2d c = Eigen::Vector2d(col + 0.5, y + 0.5) - q[0];
        const double s = (c.x() * e2.y() - c.y() * e2.x()) / det;
        const double t = (e1.x() * c.y() - e1.y() * c.x()) / det;
        Eigen::Vector3d bary(1.0 - s - t, s, t);
        double outside = 0.0;
        if (bary.minCoeff() < 0.0) {
          // Clamp onto the triangle (a close stand-in for its nearest point) and measure.
          bary = bary.cwiseMax(0.0);
          bary /= bary.sum();
          const Eigen::Vector2d on = bary[0] * q[0] + bary[1] * q[1] + bary[2] * q[2];
          outside = (on - (c + q[0])).norm();
          if (outside > 1.0) continue;
        }
        TexelSource& source = sources[static_cast<size_t>(size - 1 - y) * size + col];
        if (outside < source.outside) source = {static_cast<int>(f), bary, outside};
      }
    }
  }
  return sources;
}

cv::Vec4b to_texel(const Eigen::Vector4f& rgba) {
  cv::Vec4b texel;
  for (int c = 0; c < 4; ++c) texel[c] = cv::saturate_cast<uchar>(std::lround(std::clamp(rgba[c], 0.0f, 1.0f) * 255.0f));
  return texel;
}

// Telea inpainting of the masked texels, colour and alpha separately (cv::inpaint takes 1 or 3
// channels).
void inpaint_rgba(cv::Mat& rgba, const cv::Mat& mask, double radius) {
  if (cv::countNonZero(mask) == 0) return;
  cv::Mat rgb, alpha;
  cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
  cv::extractChannel(rgba, alpha, 3);
  cv::inpaint(rgb, mask, rgb, radius, cv::INPAINT_TELEA);
  cv::inpaint(alpha, mask, alpha, radius, cv::INPAINT_TELEA);
  cv::Mat channels[4];
  cv::split(rgb, channels);
  channels[3] = alpha;
  cv::merge(channels, 4, rgba);
}

// Grows the colours of `filled` texels outwards over texels outside every chart, one ring per
// step (each new texel the mean of its filled 8-neighbours). cv::inpaint would do the same but is
// far slower on the thin bands around hundreds of charts.
void grow_gutter(cv::Mat& rgba, cv::Mat filled, const cv::Mat& charts, int steps) {
  filled = filled.clone();
  for (int step = 0; step < steps; ++step) {
    cv::Mat next = filled.clone();
    for (int row = 0; row < rgba.rows; ++row) {
      for (int col = 0; col < rgba.cols; ++col) {
        if (filled.at<uchar>(row, col) || charts.at<uchar>(row, col)) continue;
        cv::Vec4i sum(0, 0, 0, 0);
        int count = 0;
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const int r = row + dr, c = col + dc;
            if (r < 0 || c < 0 || r >= rgba.rows || c >= rgba.cols || !filled.at<uchar>(r, c)) continue;
            sum += cv::Vec4i(rgba.at<cv::Vec4b>(r, c));
            ++count;
          }
        }
        if (count == 0) continue;
        cv::Vec4b& texel = rgba.at<cv::Vec4b>(row, col);
        for (int k = 0; k < 4; ++k) texel[k] = static_cast<uchar>((sum[k] + count / 2) / count);
        next.at<uchar>(row, col) = 255;
      }
    }
    filled = next;
  }
}

}  // namespace

cv::Mat bake_texture(const Mesh& original, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                     const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV, const BakeOptions& options) {
  if (!(options.reach > 0.0)) throw GeometryError("bake: the search reach must be positive");
  if (options.size <= 0) throw GeometryError("bake: the texture size must be positive");
  const TriangleTree tree(original.V, original.F);
  const int size = options.size;
  const std::vector<TexelSource> sources = texel_sources(F, UV, FUV, size);
  std::vector<int> texels;
  for (size_t i = 0; i < sources.size(); ++i) {
    if (sources[i].face >= 0) texels.push_back(static_cast<int>(i));
  }
  // Face normals aim the search; area-weighted vertex normals, interpolated, are how a renderer
  // shades the new surface, so the detail term compares the original's normals with those.
  std::vector<Eigen::Vector3d> normal(static_cast<size_t>(F.rows()));
  Eigen::MatrixXd vertex_normal = Eigen::MatrixXd::Zero(V.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3d area_normal = (b - a).cross(c - a);
    normal[f] = area_normal.normalized();
    for (int k = 0; k < 3; ++k) vertex_normal.row(F(f, k)) += area_normal.transpose();
  }

  cv::Mat texture(size, size, CV_8UC4, cv::Scalar::all(0));
  cv::Mat found(size, size, CV_8UC1, cv::Scalar::all(0));
  auto bake_range = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const int texel = texels[i];
      const TexelSource& source = sources[static_cast<size_t>(texel)];
      const Eigen::Vector3d n = normal[source.face];
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) p += source.bary[k] * V.row(F(source.face, k)).transpose();
      std::optional<TriangleTree::Hit> hit;
      if (n.allFinite()) hit = tree.nearest_along(p, n, options.reach);
      if (!hit) {
        const TriangleTree::Hit nearest = tree.closest(p);
        if (nearest.distance <= options.reach) hit = nearest;
      }
      if (!hit) continue;
      const Eigen::Vector3d bary = barycentric(original, hit->face, hit->point);
      Eigen::Vector4f color = surface_color(original, hit->face, bary);
      Eigen::Vector3d n_smooth = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) n_smooth += source.bary[k] * vertex_normal.row(F(source.face, k)).transpose();
      n_smooth.normalize();
      if (options.detail_strength > 0.0 && n_smooth.allFinite()) {
        // |cos|: a thin sheet is wrapped from both sides, each side facing one of its normals.
        const Eigen::Vector3d n_original = surface_normal(original, hit->face, bary, face_normal(original, hit->face));
        const double shade = 1.0 - options.detail_strength * (1.0 - std::abs(n_original.dot(n_smooth)));
        color.head<3>() *= static_cast<float>(std::clamp(shade, 0.0, 1.0));
      }
      texture.at<cv::Vec4b>(texel / size, texel % size) = to_texel(color);
      found.at<uchar>(texel / size, texel % size) = 255;
    }
  };
  const size_t threads = std::max<size_t>(1, options.threads > 0 ? static_cast<size_t>(options.threads)
                                                                  : std::thread::hardware_concurrency());
  // Interleaved blocks, so that threads get similar mixes of easy and hard texels.
  const size_t block = 4096;
  std::vector<std::thread> workers;
  for (size_t t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      for (size_t begin = t * block; begin < texels.size(); begin += threads * block) {
        bake_range(begin, std::min(texels.size(), begin + block));
      }
    });
  }
  for (std::thread& worker : workers) worker.join();

  // The gutter first, so that holes at a chart's border are inpainted from colours, not from the
  // empty background; further out stays empty.
  cv::Mat charts(size, size, CV_8UC1, cv::Scalar::all(0));
  for (const int texel : texels) charts.at<uchar>(texel / size, texel % size) = 255;
  grow_gutter(texture, found, charts, options.gutter);
  inpaint_rgba(texture, charts & ~found, options.inpaint_radius);
  return texture;
}

}  // namespace auvnet::geometry
