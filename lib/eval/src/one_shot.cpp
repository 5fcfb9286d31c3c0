#include "auvnet/eval/one_shot.h"

#include <cmath>

#include "auvnet/eval/error.h"
#include "auvnet/eval/iou.h"
#include "auvnet/eval/label_images.h"
#include "nearest.h"

namespace auvnet::eval {

std::string method_name(Method method) {
  switch (method) {
    case Method::learned: return "learned";
    case Method::prior: return "prior";
    case Method::nearest: return "nearest";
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

ExemplarScores score_exemplar(const std::vector<ShapeEval>& shapes, size_t exemplar, int charts,
                              const texture::ChartFrames& prior_frame, int label_size) {
  const ShapeEval& e = shapes.at(exemplar);
  if (e.face_labels.size() == 0) throw EvalError("exemplar " + e.name + " was prepared without its mesh");
  const geometry::Mesh& mesh = e.aligned.mesh;
  const int parts = static_cast<int>(e.part_names.size());

  const LabelImages learned = rasterise_labels(mesh.V, mesh.F, mesh.UV, mesh.FUV, mesh.FM, e.face_labels, charts, label_size);
  // A vertex of faces in both charts takes one texture coordinate per chart: index them per chart.
  Eigen::MatrixXd prior_uv_by_chart(e.prior_vertex_uv.rows() * charts, 2);
  for (int k = 0; k < charts; ++k)
    for (Eigen::Index v = 0; v < e.prior_vertex_uv.rows(); ++v)
      prior_uv_by_chart.row(k * e.prior_vertex_uv.rows() + v) = prior_frame.to_texture(k, e.prior_vertex_uv.row(v).transpose()).transpose();
  Eigen::MatrixXi prior_fuv = mesh.F;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) prior_fuv.row(f).array() += e.prior_face_chart[f] * static_cast<int>(e.prior_vertex_uv.rows());
  const LabelImages prior = rasterise_labels(mesh.V, mesh.F, prior_uv_by_chart, prior_fuv, e.prior_face_chart, e.face_labels,
                                             charts, label_size);
  const NearestPoints exemplar_points(e.points);

  ExemplarScores scores;
  scores.exemplar = e.name;
  const size_t methods = std::size(kMethods);
  scores.shape_mean.assign(methods, {});
  std::vector<std::vector<double>> part_sum(methods, std::vector<double>(static_cast<size_t>(parts), 0));
  std::vector<std::vector<int>> part_count(methods, std::vector<int>(static_cast<size_t>(parts), 0));
  for (size_t s = 0; s < shapes.size(); ++s) {
    if (s == exemplar) continue;
    const ShapeEval& t = shapes[s];
    if (t.part_names != e.part_names) throw EvalError(t.name + ": its part names differ from the exemplar " + e.name + "'s");
    for (size_t m = 0; m < methods; ++m) {
      Eigen::VectorXi predicted(t.points.rows());
      for (Eigen::Index i = 0; i < t.points.rows(); ++i) {
        switch (kMethods[m]) {
          case Method::learned: predicted[i] = learned.at(t.learned_chart[i], t.learned_tex.row(i).transpose()); break;
          case Method::prior:
            predicted[i] = prior.at(t.prior_chart[i], prior_frame.to_texture(t.prior_chart[i], t.prior_uv.row(i).transpose()));
            break;
          case Method::nearest: predicted[i] = e.truth[exemplar_points.nearest(t.points.row(i).transpose())]; break;
        }
      }
      const PartIou iou = part_iou(t.truth, predicted, parts);
      if (std::isnan(iou.mean)) continue;  // a shape with no labelled point
      scores.shape_mean[m].push_back(iou.mean);
      for (size_t p = 0; p < static_cast<size_t>(parts); ++p) {
        if (std::isnan(iou.per_part[p])) continue;
        part_sum[m][p] += iou.per_part[p];
        ++part_count[m][p];
      }
    }
  }
  scores.learned_labels = learned;
  scores.prior_labels = prior;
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
