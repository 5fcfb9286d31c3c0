#include "auvnet/geometry/uv_raster.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace auvnet::geometry {

std::vector<TexelSource> rasterize_uv(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV,
                                      const std::vector<int>& faces, int size, const Eigen::VectorXd& priority) {
  std::vector<TexelSource> sources(static_cast<size_t>(size) * size);
  std::vector<double> winner(sources.size(), -INFINITY);  // priority of the face inside each texel
  for (const int f : faces) {
    // Texel space with v upwards: texel (col, row) has its centre at (col + 0.5, size - row - 0.5).
    Eigen::Vector2d q[3];
    for (int k = 0; k < 3; ++k) q[k] = UV.row(FUV(f, k)).transpose() * size;
    const Eigen::Vector2d e1 = q[1] - q[0], e2 = q[2] - q[0];
    const double det = e1.x() * e2.y() - e1.y() * e2.x();
    if (!(std::abs(det) > 1e-12)) continue;
    const double rank = priority.size() > 0 ? priority[f] : 0.0;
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
        const size_t texel = static_cast<size_t>(size - 1 - y) * size + col;
        TexelSource& source = sources[texel];
        const bool wins = outside == 0.0 ? (source.outside > 0.0 || rank > winner[texel]) : outside < source.outside;
        if (!wins) continue;
        source = {f, bary, outside};
        if (outside == 0.0) winner[texel] = rank;
      }
    }
  }
  return sources;
}

std::vector<int> all_faces(Eigen::Index count) {
  std::vector<int> faces(static_cast<size_t>(count));
  std::iota(faces.begin(), faces.end(), 0);
  return faces;
}

}  // namespace auvnet::geometry
