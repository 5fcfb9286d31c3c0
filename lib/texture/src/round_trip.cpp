#include "auvnet/texture/round_trip.h"

#include <algorithm>

#include "auvnet/geometry/sample.h"
#include "auvnet/geometry/surface_point.h"
#include "auvnet/geometry/texture_lookup.h"
#include "auvnet/texture/error.h"

namespace auvnet::texture {

RoundTripError round_trip_error(const geometry::Mesh& original, const AlignedShape& shape, int samples,
                                std::uint64_t seed) {
  if (original.F.rows() != shape.mesh.F.rows()) {
    throw TextureError("round trip: the exported mesh has other faces than the original");
  }
  const geometry::PointCloud cloud = geometry::sample_surface(original, samples, seed);
  RoundTripError error;
  long covered = 0, own = 0;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const int f = cloud.face[i];
    const Eigen::Vector3d bary = geometry::barycentric(original, f, cloud.points.row(i).cast<double>().transpose());
    Eigen::Vector2d uv = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) uv += bary[k] * shape.mesh.UV.row(shape.mesh.FUV(f, k)).transpose();
    const ChartTexture& chart = shape.charts[shape.mesh.FM[f]];
    const Eigen::Vector4d read = geometry::lookup_bilinear(chart.rgba, uv.x(), uv.y()).cast<double>();
    const Eigen::Vector4d difference = 255.0 * (read - cloud.colors.row(i).cast<double>().transpose()).cwiseAbs();
    const int size = chart.rgba.cols;
    const int col = std::clamp(static_cast<int>(uv.x() * size), 0, size - 1);
    const int row = std::clamp(static_cast<int>((1.0 - uv.y()) * size), 0, size - 1);
    const int owner = chart.face.at<int>(row, col);
    error.all += difference;
    if (owner >= 0) error.covered += difference, ++covered;
    if (owner == f) error.own += difference, ++own;
  }
  error.points = static_cast<long>(cloud.size());
  error.all /= std::max<double>(1, error.points);
  error.covered /= std::max<long>(1, covered);
  error.own /= std::max<long>(1, own);
  error.covered_share = static_cast<double>(covered) / std::max<long>(1, error.points);
  error.own_share = static_cast<double>(own) / std::max<long>(1, error.points);
  return error;
}

}  // namespace auvnet::texture
