#include "auvnet/eval/uv_overlap.h"

#include <algorithm>
#include <string>

#include "auvnet/eval/error.h"
#include "auvnet/texture/aligned_shape.h"

namespace auvnet::eval {

OverlapResult texel_overlap(const Eigen::MatrixXd& points, const Eigen::VectorXi& chart, const Eigen::MatrixXd& tex,
                            int charts, int resolution, double distance) {
  if (chart.size() != points.rows() || tex.rows() != points.rows()) {
    throw EvalError("texel_overlap: points, charts and texture coordinates differ in count");
  }
  // Points grouped by texel: sort the point indices by (chart, texel).
  const long texels = static_cast<long>(resolution) * resolution;
  std::vector<std::pair<long, Eigen::Index>> keyed;
  keyed.reserve(static_cast<size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (chart[i] < 0 || chart[i] >= charts) throw EvalError("texel_overlap: chart " + std::to_string(chart[i]) + " out of range");
    const long col = std::clamp(static_cast<long>(tex(i, 0) * resolution), 0L, static_cast<long>(resolution) - 1);
    const long row = std::clamp(static_cast<long>((1.0 - tex(i, 1)) * resolution), 0L, static_cast<long>(resolution) - 1);
    keyed.emplace_back(chart[i] * texels + row * resolution + col, i);
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<long> occupied(static_cast<size_t>(charts), 0), overlapped(occupied);
  const double squared = distance * distance;
  for (size_t begin = 0; begin < keyed.size();) {
    size_t end = begin;
    while (end < keyed.size() && keyed[end].first == keyed[begin].first) ++end;
    // Exact: any pair of the texel's points farther apart than `distance`.
    bool far = false;
    for (size_t a = begin; a < end && !far; ++a)
      for (size_t b = a + 1; b < end && !far; ++b)
        far = (points.row(keyed[a].second) - points.row(keyed[b].second)).squaredNorm() > squared;
    const size_t k = static_cast<size_t>(keyed[begin].first / texels);
    ++occupied[k];
    if (far) ++overlapped[k];
    begin = end;
  }
  OverlapResult result;
  for (size_t k = 0; k < occupied.size(); ++k) {
    result.per_chart.push_back(occupied[k] ? double(overlapped[k]) / double(occupied[k]) : 0.0);
    result.occupied += occupied[k];
    result.overlapped += overlapped[k];
  }
  result.total = result.occupied ? double(result.overlapped) / double(result.occupied) : 0.0;
  return result;
}

OverlapResult mesh_overlap(const geometry::Mesh& aligned, const Eigen::MatrixXd& points, const Eigen::VectorXi& face,
                           int charts, int resolution, double distance) {
  if (face.size() != points.rows()) throw EvalError("mesh_overlap: points and their faces differ in count");
  if (aligned.FUV.rows() != aligned.F.rows() || aligned.FM.size() != aligned.F.rows()) {
    throw EvalError("mesh_overlap: the mesh has no UV faces or charts for its faces");
  }
  const texture::PointTexels located = texture::locate_points(aligned, points, face);
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (located.chart[i] >= 0) kept.push_back(i);
  }
  const Eigen::Index n = static_cast<Eigen::Index>(kept.size());
  Eigen::MatrixXd at(n, 3), tex(n, 2);
  Eigen::VectorXi chart(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Index i = kept[static_cast<size_t>(j)];
    at.row(j) = points.row(i);
    tex.row(j) = located.tex.row(i);
    chart[j] = located.chart[i];
  }
  return texel_overlap(at, chart, tex, charts, resolution, distance);
}

}  // namespace auvnet::eval
