#include "auvnet/eval/uv_distortion.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "auvnet/eval/error.h"

namespace auvnet::eval {

namespace {

// Twice the signed UV area of face f (positive: counter-clockwise).
double signed_uv_area2(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV, Eigen::Index f) {
  const Eigen::Vector2d a = UV.row(FUV(f, 0)), b = UV.row(FUV(f, 1)), c = UV.row(FUV(f, 2));
  const Eigen::Vector2d e1 = b - a, e2 = c - a;
  return e1.x() * e2.y() - e1.y() * e2.x();
}

}  // namespace

FaceDistortion face_distortion(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV,
                               const Eigen::MatrixXi& FUV, const Eigen::VectorXi& face_chart) {
  const Eigen::Index n = F.rows();
  if (FUV.rows() != n || face_chart.size() != n) throw EvalError("face_distortion: faces, UV faces and charts differ in count");
  const int charts = n > 0 ? face_chart.maxCoeff() + 1 : 0;
  FaceDistortion d;
  d.area = Eigen::VectorXd::Constant(n, NAN);
  d.angle = Eigen::VectorXd::Constant(n, NAN);
  d.weight.resize(n);
  d.flipped.assign(static_cast<size_t>(n), false);
  d.collapsed.assign(static_cast<size_t>(n), false);
  Eigen::VectorXd uv_area2(n);
  std::vector<double> chart_area(static_cast<size_t>(charts), 0), chart_uv_area(chart_area), chart_signed(chart_area);
  for (Eigen::Index f = 0; f < n; ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    d.weight[f] = 0.5 * (b - a).cross(c - a).norm();
    uv_area2[f] = signed_uv_area2(UV, FUV, f);
    const size_t k = static_cast<size_t>(std::max(0, face_chart[f]));
    chart_area[k] += d.weight[f];
    chart_uv_area[k] += 0.5 * std::abs(uv_area2[f]);
    chart_signed[k] += uv_area2[f];  // the prevailing orientation, weighted by UV area
  }
  const double total_area = d.weight.sum();
  for (Eigen::Index f = 0; f < n; ++f) {
    const size_t k = static_cast<size_t>(std::max(0, face_chart[f]));
    // Degenerate in 3D (relative to the shape): no direction to measure, left out.
    if (d.weight[f] <= 1e-14 * total_area || chart_uv_area[k] <= 0) continue;
    if (std::abs(uv_area2[f]) <= 1e-14 * chart_uv_area[k]) {
      d.collapsed[static_cast<size_t>(f)] = true;
      continue;
    }
    d.flipped[static_cast<size_t>(f)] = (uv_area2[f] > 0) != (chart_signed[k] > 0);
    // Orthonormal frame (x along the first edge) of the 3D triangle: edges as 2D columns.
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3d e1 = b - a, e2 = c - a;
    const Eigen::Vector3d x = e1.normalized();
    const Eigen::Vector3d y = (e2 - e2.dot(x) * x).normalized();
    Eigen::Matrix2d P, Q;
    P << e1.dot(x), e2.dot(x), e1.dot(y), e2.dot(y);
    const Eigen::Vector2d u1 = UV.row(FUV(f, 1)) - UV.row(FUV(f, 0)), u2 = UV.row(FUV(f, 2)) - UV.row(FUV(f, 0));
    Q << u1.x(), u2.x(), u1.y(), u2.y();
    const double scale = std::sqrt(chart_uv_area[k] / chart_area[k]);
    const Eigen::Matrix2d J = Q * P.inverse() / scale;
    const Eigen::Vector2d s = Eigen::JacobiSVD<Eigen::Matrix2d>(J).singularValues();
    d.area[f] = std::abs(std::log(s[0] * s[1]));
    d.angle[f] = s[0] / s[1] - 1.0;
  }
  return d;
}

FlipShare flip_share(const FaceDistortion& d) {
  FlipShare share;
  const double total = d.weight.sum();
  if (!(total > 0)) return share;
  for (Eigen::Index f = 0; f < d.weight.size(); ++f) {
    if (d.flipped[static_cast<size_t>(f)]) share.flipped += d.weight[f];
    if (d.collapsed[static_cast<size_t>(f)]) share.collapsed += d.weight[f];
  }
  share.flipped /= total;
  share.collapsed /= total;
  return share;
}

WeightedSummary weighted_summary(const Eigen::VectorXd& values, const Eigen::VectorXd& weights) {
  std::vector<std::pair<double, double>> finite;
  double total = 0, sum = 0;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]) || weights[i] <= 0) continue;
    finite.emplace_back(values[i], weights[i]);
    total += weights[i];
    sum += values[i] * weights[i];
  }
  WeightedSummary summary;
  if (total <= 0) return {NAN, NAN};
  summary.mean = sum / total;
  std::sort(finite.begin(), finite.end());
  double below = 0;
  summary.p95 = finite.back().first;
  for (const auto& [value, weight] : finite) {
    below += weight;
    if (below >= 0.95 * total) {
      summary.p95 = value;
      break;
    }
  }
  return summary;
}

}  // namespace auvnet::eval
