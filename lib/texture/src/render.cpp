#include "auvnet/texture/render.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "auvnet/geometry/surface_point.h"
#include "auvnet/texture/error.h"

namespace auvnet::texture {

cv::Mat render_preview(const geometry::Mesh& mesh, const Eigen::Vector3d& eye, const Eigen::Vector3d& up, int width,
                       int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw TextureError("a preview of " + std::to_string(width) + " x " + std::to_string(height) +
                       " pixels: each side must be from 1 to 16384");
  }
  if (mesh.V.rows() == 0) throw TextureError("a preview of a mesh without vertices");
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  const Eigen::Vector3d back = eye.normalized();  // from the mesh towards the viewer
  const Eigen::Vector3d right = up.cross(back).normalized();
  const Eigen::Vector3d top = back.cross(right);
  // Fit the mesh's extent in the image plane.
  Eigen::Vector2d extent = Eigen::Vector2d::Constant(1e-12);
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(mesh.V.row(i)) - centre;
    extent = extent.cwiseMax(Eigen::Vector2d(std::abs(d.dot(right)), std::abs(d.dot(top))));
  }
  const double scale = 0.48 * std::min(width / extent.x(), height / extent.y());
  auto to_screen = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - centre;
    return Eigen::Vector3d(0.5 * width + scale * d.dot(right), 0.5 * height - scale * d.dot(top), d.dot(back));
  };
  cv::Mat image(height, width, CV_8UC3, cv::Scalar::all(255));
  std::vector<double> depth(static_cast<size_t>(width) * height, -INFINITY);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    Eigen::Vector3d s[3];
    for (int k = 0; k < 3; ++k) s[k] = to_screen(mesh.V.row(mesh.F(f, k)));
    const double det = (s[1].x() - s[0].x()) * (s[2].y() - s[0].y()) - (s[1].y() - s[0].y()) * (s[2].x() - s[0].x());
    if (std::abs(det) < 1e-12) continue;
    const double shade = 0.35 + 0.65 * std::abs(geometry::face_normal(mesh, f).dot(back));
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({s[0].x(), s[1].x(), s[2].x()}))));
    const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max({s[0].x(), s[1].x(), s[2].x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({s[0].y(), s[1].y(), s[2].y()}))));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max({s[0].y(), s[1].y(), s[2].y()}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5 - s[0].x(), py = y + 0.5 - s[0].y();
        const double b1 = (px * (s[2].y() - s[0].y()) - py * (s[2].x() - s[0].x())) / det;
        const double b2 = ((s[1].x() - s[0].x()) * py - (s[1].y() - s[0].y()) * px) / det;
        const Eigen::Vector3d bary(1.0 - b1 - b2, b1, b2);
        if (bary.minCoeff() < 0.0) continue;
        const double z = bary[0] * s[0].z() + bary[1] * s[1].z() + bary[2] * s[2].z();
        double& nearest = depth[static_cast<size_t>(y) * width + x];
        if (z <= nearest) continue;
        nearest = z;
        const Eigen::Vector4f c = geometry::surface_color(mesh, f, bary);
        // Translucent texels over the white background, so glass reads as glass.
        auto channel = [&](int i) { return cv::saturate_cast<uchar>(255.0 * (shade * c[i] * c[3] + (1.0 - c[3]))); };
        image.at<cv::Vec3b>(y, x) = cv::Vec3b(channel(2), channel(1), channel(0));
      }
    }
  }
  return image;
}

cv::Mat contact_sheet(const std::vector<std::vector<cv::Mat>>& rows, const std::vector<std::string>& row_labels,
                      const std::vector<std::string>& column_labels) {
  if (rows.empty() || rows[0].empty()) throw TextureError("a contact sheet needs at least one image");
  const cv::Size cell = rows[0][0].size();
  const int left = row_labels.empty() ? 0 : 120, top = column_labels.empty() ? 0 : 28;
  size_t columns = 0;
  for (const auto& row : rows) columns = std::max(columns, row.size());
  cv::Mat sheet(top + cell.height * static_cast<int>(rows.size()), left + cell.width * static_cast<int>(columns), CV_8UC3,
                cv::Scalar::all(255));
  auto caption = [&](const std::string& text, cv::Point at) {
    cv::putText(sheet, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar::all(0), 1, cv::LINE_AA);
  };
  for (size_t c = 0; c < column_labels.size() && c < columns; ++c) {
    caption(column_labels[c], {left + static_cast<int>(c) * cell.width + 6, top - 8});
  }
  for (size_t r = 0; r < rows.size(); ++r) {
    const int y = top + static_cast<int>(r) * cell.height;
    if (r < row_labels.size()) caption(row_labels[r], {6, y + cell.height / 2});
    for (size_t c = 0; c < rows[r].size(); ++c) {
      if (rows[r][c].size() != cell || rows[r][c].type() != CV_8UC3) {
        throw TextureError("contact sheet: the images differ in size or type");
      }
      rows[r][c].copyTo(sheet(cv::Rect(left + static_cast<int>(c) * cell.width, y, cell.width, cell.height)));
    }
  }
  return sheet;
}

}  // namespace auvnet::texture
