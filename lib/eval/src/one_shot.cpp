#include "auvnet/eval/one_shot.h"

#include <cmath>

#include "auvnet/eval/error.h"
#include "auvnet/eval/iou.h"
#include "auvnet/eval/label_images.h"
#include "auvnet/eval/point_transfer.h"

namespace auvnet::eval {

std::string method_name(Method method) {
  switch (method) {
    case Method::learned: return "learned";
    case Method::learned_uv: return "learned-uv";
    case Method::learned_box: return "learned-box";
    case Method::prior: return "prior";
    case Method::nearest: return "nearest";
    case Method::nearest_box: return "nearest-box";
  }
  return "?";
}

texture::ChartFrames prior_frames(const std::vector<ShapeEval>& shapes, int charts, double margin) {
  texture::ChartFrames frames;
  frames.lo.assign(static_cast<size_t>(charts), Eigen::Vector2d::Constant(INFINITY));
  frames.hi.assign(static_cast<size_t>(charts), Eigen::Vector2d::Constant(-INFINITY));
  for (const ShapeEval& shape : shapes) {
    for (Eigen::Index i = 0; i < shape.prior_uv.rows(); ++i) {
      const size_t k = static_cast<size_t>(shape.prior_chart[i]);
      if (k >= frames.lo.size()) throw EvalError(shape.name + ": prior chart " + std::to_string(k) + " beyond the run's charts");
      frames.lo[k] = frames.lo[k].cwiseMin(shape.prior_uv.row(i).transpose());
      frames.hi[k] = frames.hi[k].cwiseMax(shape.prior_uv.row(i).transpose());
    }
  }
  for (size_t k = 0; k < frames.lo.size(); ++k) {
    if (!std::isfinite(frames.lo[k].x())) {  // a chart the prior never uses: any valid box
      frames.lo[k].setZero();
      frames.hi[k].setOnes();
    }
    const Eigen::Vector2d pad = ((frames.hi[k] - frames.lo[k]) * margin).cwiseMax(1e-9);
    frames.lo[k] -= pad;
    frames.hi[k] += pad;
  }
  return frames;
}

ExemplarLabels prepare_exemplar(const ShapeEval& e, int charts, const texture::ChartFrames& prior_frame, int label_size) {
  if (e.face_labels.size() == 0) throw EvalError("exemplar " + e.name + " was prepared without its mesh");
  const geometry::Mesh& mesh = e.aligned.mesh;
  ExemplarLabels labels;
  labels.prior_frame = prior_frame;
  labels.learned = rasterise_labels(mesh.V, mesh.F, mesh.UV, mesh.FUV, mesh.FM, e.face_labels, charts, label_size);
  // A vertex of faces in both charts takes one texture coordinate per chart: index them per chart.
  Eigen::MatrixXd prior_uv_by_chart(e.prior_vertex_uv.rows() * charts, 2);
  for (int k = 0; k < charts; ++k)
    for (Eigen::Index v = 0; v < e.prior_vertex_uv.rows(); ++v)
      prior_uv_by_chart.row(k * e.prior_vertex_uv.rows() + v) = prior_frame.to_texture(k, e.prior_vertex_uv.row(v).transpose()).transpose();
  Eigen::MatrixXi prior_fuv = mesh.F;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) prior_fuv.row(f).array() += e.prior_face_chart[f] * static_cast<int>(e.prior_vertex_uv.rows());
  labels.prior = rasterise_labels(mesh.V, mesh.F, prior_uv_by_chart, prior_fuv, e.prior_face_chart, e.face_labels, charts,
                                  label_size);
  return labels;
}

Eigen::VectorXi carry_labels(Method method, const ShapeEval& e, const ExemplarLabels& labels, const ShapeEval& t) {
  const Eigen::Index n = t.points.rows();
  Eigen::VectorXi predicted(n);
  switch (method) {
    case Method::learned:
      for (Eigen::Index i = 0; i < n; ++i) predicted[i] = labels.learned.at(t.learned_chart[i], t.learned_tex.row(i).transpose());
      return predicted;
    case Method::learned_uv: return chart_nearest_labels(e.learned_chart, e.learned_tex, e.truth, t.learned_chart, t.learned_tex);
    case Method::learned_box:
      return chart_nearest_labels(e.learned_chart, texture_and_box(e.learned_tex, e.points), e.truth, t.learned_chart,
                                  texture_and_box(t.learned_tex, t.points));
    case Method::prior:
      for (Eigen::Index i = 0; i < n; ++i) {
        const int k = t.prior_chart[i];
        predicted[i] = labels.prior.at(k, labels.prior_frame.to_texture(k, t.prior_uv.row(i).transpose()));
      }
      return predicted;
    case Method::nearest: return nearest_labels(e.points, e.truth, t.points);
    case Method::nearest_box: return nearest_labels(unit_box(e.points), e.truth, unit_box(t.points));
  }
  throw EvalError("carry_labels: an unknown method");
}

ExemplarScores score_exemplar(const std::vector<ShapeEval>& shapes, size_t exemplar, int charts,
                              const texture::ChartFrames& prior_frame, int label_size) {
  const ShapeEval& e = shapes.at(exemplar);
  const int parts = static_cast<int>(e.part_names.size());
  ExemplarScores scores;
  scores.exemplar = e.name;
  scores.labels = prepare_exemplar(e, charts, prior_frame, label_size);
  const size_t methods = std::size(kMethods);
  scores.shape_mean.assign(methods, {});
  std::vector<std::vector<double>> part_sum(methods, std::vector<double>(static_cast<size_t>(parts), 0));
  std::vector<std::vector<int>> part_count(methods, std::vector<int>(static_cast<size_t>(parts), 0));
  for (size_t s = 0; s < shapes.size(); ++s) {
    if (s == exemplar) continue;
    const ShapeEval& t = shapes[s];
    if (t.part_names != e.part_names) throw EvalError(t.name + ": its part names differ from the exemplar " + e.name + "'s");
    for (size_t m = 0; m < methods; ++m) {
      const PartIou iou = part_iou(t.truth, carry_labels(kMethods[m], e, scores.labels, t), parts);
      if (std::isnan(iou.mean)) continue;  // a shape with no labelled point
      scores.shape_mean[m].push_back(iou.mean);
      for (size_t p = 0; p < static_cast<size_t>(parts); ++p) {
        if (std::isnan(iou.per_part[p])) continue;
        part_sum[m][p] += iou.per_part[p];
        ++part_count[m][p];
      }
    }
  }
  for (size_t m = 0; m < methods; ++m) {
    double sum = 0;
    for (double v : scores.shape_mean[m]) sum += v;
    scores.mean.push_back(scores.shape_mean[m].empty() ? NAN : sum / double(scores.shape_mean[m].size()));
    scores.part_mean.emplace_back();
    for (size_t p = 0; p < static_cast<size_t>(parts); ++p)
      scores.part_mean[m].push_back(part_count[m][p] ? part_sum[m][p] / part_count[m][p] : NAN);
  }
  return scores;
}

}  // namespace auvnet::eval
