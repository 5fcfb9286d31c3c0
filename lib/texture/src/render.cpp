#include "auvnet/texture/render.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "auvnet/geometry/surface_point.h"
#include "auvnet/texture/error.h"

namespace auvnet::texture {
namespace {

// The one triangle loop of both renderers. S holds #V by 3 screen positions: pixel x, pixel y
// (pixel centres at +.5) and a depth key that is linear in screen space, larger nearer; a
// non-finite row drops its faces. Calls pixel(f, x, y, bary) for every pixel centre inside face f
// that is nearer than all drawn there before (faces in order, the first of equal depths kept),
// bary its screen-space barycentric coordinates. Faces of no area on screen are skipped.
template <typename Pixel>
void rasterise_faces(const Eigen::MatrixXd& S, const Eigen::MatrixXi& F, int width, int height, const Pixel& pixel) {
  std::vector<double> depth(static_cast<size_t>(width) * height, -INFINITY);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    Eigen::Vector3d s[3];
    for (int k = 0; k < 3; ++k) s[k] = S.row(F(f, k));
    if (!s[0].allFinite() || !s[1].allFinite() || !s[2].allFinite()) continue;
    const double det = (s[1].x() - s[0].x()) * (s[2].y() - s[0].y()) - (s[1].y() - s[0].y()) * (s[2].x() - s[0].x());
    if (std::abs(det) < 1e-12) continue;
    // Clamped before the cast: a corner just in front of the camera can lie far outside any int.
    const int x0 = static_cast<int>(std::max(0.0, std::floor(std::min({s[0].x(), s[1].x(), s[2].x()}))));
    const int x1 = static_cast<int>(std::min(width - 1.0, std::ceil(std::max({s[0].x(), s[1].x(), s[2].x()}))));
    const int y0 = static_cast<int>(std::max(0.0, std::floor(std::min({s[0].y(), s[1].y(), s[2].y()}))));
    const int y1 = static_cast<int>(std::min(height - 1.0, std::ceil(std::max({s[0].y(), s[1].y(), s[2].y()}))));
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
        pixel(f, x, y, bary);
      }
    }
  }
}

// Per face, a headlight's Lambert term over an ambient floor; towards(f) is the unit direction
// from face f to the viewer. Either side of a face is lit: meshes come with any winding.
template <typename Towards>
Eigen::VectorXd headlight(const geometry::Mesh& mesh, const Towards& towards) {
  Eigen::VectorXd shade(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    shade[f] = 0.35 + 0.65 * std::abs(geometry::face_normal(mesh, f).dot(towards(f)));
  }
  return shade;
}

// A shaded RGBA texel over a grey background (1 white, 0 black), as BGR bytes: translucent
// texels show what is behind them, so glass reads as glass.
cv::Vec3b shaded_bgr(const Eigen::Vector4f& c, double shade, double background) {
  auto channel = [&](int i) {
    return cv::saturate_cast<uchar>(255.0 * (shade * c[i] * c[3] + background * (1.0 - c[3])));
  };
  return {channel(2), channel(1), channel(0)};
}

}  // namespace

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
  Eigen::MatrixXd S(mesh.V.rows(), 3);  // orthographic: the depth key is the distance towards the viewer
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(mesh.V.row(i)) - centre;
    S.row(i) = Eigen::RowVector3d(0.5 * width + scale * d.dot(right), 0.5 * height - scale * d.dot(top), d.dot(back));
  }
  const Eigen::VectorXd shade = headlight(mesh, [&](Eigen::Index) { return back; });
  cv::Mat image(height, width, CV_8UC3, cv::Scalar::all(255));
  rasterise_faces(S, mesh.F, width, height, [&](Eigen::Index f, int x, int y, const Eigen::Vector3d& bary) {
    image.at<cv::Vec3b>(y, x) = shaded_bgr(geometry::surface_color(mesh, f, bary), shade[f], 1.0);
  });
  return image;
}

cv::Mat render_view(const geometry::Mesh& mesh, const Camera& camera) {
  const Eigen::Matrix<double, 3, 4> P = camera.projection();
  if (mesh.V.rows() == 0) throw TextureError("a view of a mesh without vertices");
  const double near_plane = 1e-3 * (camera.target - camera.eye).norm();
  // 1 / depth is linear in screen space: the z-buffer's key, and the weight that makes the
  // barycentric coordinates perspective-correct.
  Eigen::MatrixXd S(mesh.V.rows(), 3);
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    const Eigen::Vector3d h = P * Eigen::Vector3d(mesh.V.row(i)).homogeneous();
    S.row(i) = h.z() < near_plane ? Eigen::RowVector3d::Constant(NAN)
                                  : Eigen::RowVector3d(h.x() / h.z(), h.y() / h.z(), 1.0 / h.z());
  }
  const Eigen::VectorXd shade = headlight(mesh, [&](Eigen::Index f) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) centroid += mesh.V.row(mesh.F(f, k)).transpose() / 3.0;
    return Eigen::Vector3d((camera.eye - centroid).normalized());
  });
  const int side = camera.size;
  cv::Mat image(side, side, CV_8UC4, cv::Scalar::all(0));
  rasterise_faces(S, mesh.F, side, side, [&](Eigen::Index f, int x, int y, const Eigen::Vector3d& screen) {
    Eigen::Vector3d bary;  // perspective-correct: the screen weights times 1 / depth, renormalised
    for (int k = 0; k < 3; ++k) bary[k] = screen[k] * S(mesh.F(f, k), 2);
    const cv::Vec3b bgr = shaded_bgr(geometry::surface_color(mesh, f, bary / bary.sum()), shade[f], 0.0);
    image.at<cv::Vec4b>(y, x) = cv::Vec4b(bgr[0], bgr[1], bgr[2], 255);
  });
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
