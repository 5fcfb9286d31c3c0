#include "auvnet/svr/svr_eval.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>

#include "auvnet/common/names.h"
#include "auvnet/eval/view_metrics.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/sample.h"
#include "auvnet/geometry/shape_mesh.h"
#include "auvnet/svr/error.h"
#include "auvnet/svr/input_image.h"
#include "auvnet/svr/svr_model.h"
#include "auvnet/svr/training_set.h"
#include "auvnet/synth/features.h"
#include "auvnet/texture/aligned_shape.h"
#include "auvnet/texture/chart_frames.h"
#include "auvnet/texture/render.h"
#include "auvnet/texture/training_views.h"
#include "lower_errors.h"
#include "predicted_shape.h"

namespace fs = std::filesystem;

namespace auvnet::svr {
namespace {

// What every case reads: the model, the run's mapper and frames, the cameras and features.
struct Evaluation {
  explicit Evaluation(const SvrEvalOptions& o)
      : options(o),
        model(SvrModel::load(o.model)),
        mapper(o.run, o.threads),
        frames(texture::run_chart_frames(mapper, o.run)),
        cameras(texture::read_training_cameras(o.views)) {}

  fs::path view_file(const std::string& shape, int camera) const {
    return options.views / shape / texture::view_file_name(static_cast<size_t>(camera), cameras.size());
  }

  cv::Mat true_view(const std::string& shape, int camera) const {
    const fs::path file = view_file(shape, camera);
    cv::Mat view = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    if (view.empty() || view.type() != CV_8UC4) {
      throw SvrError(file.string() + ": no RGBA view here (render the measured shapes with auv-svr render)");
    }
    return view;
  }

  // The render of `mesh` through camera `camera`; an empty predicted shape is an empty image.
  cv::Mat render(const geometry::Mesh& mesh, int camera) const {
    const texture::Camera& c = cameras[static_cast<size_t>(camera)];
    if (mesh.F.rows() == 0) return cv::Mat(c.size, c.size, CV_8UC4, cv::Scalar::all(0));
    return texture::render_view(mesh, c);
  }

  // Features of BGRA views laid over white, one row per image.
  torch::Tensor features_of(const std::vector<cv::Mat>& views) const {
    std::vector<torch::Tensor> images;
    for (const cv::Mat& view : views) {
      cv::Mat rgb;
      cv::cvtColor(eval::over_white(view), rgb, cv::COLOR_BGR2RGB);
      images.push_back(torch::from_blob(rgb.data, {rgb.rows, rgb.cols, 3}, torch::kUInt8).permute({2, 0, 1}).to(torch::kFloat32) /
                       255.0);
    }
    return features.extract(torch::stack(images));
  }

  // The training shape whose view from `camera` looks most like `input` (features' L1), and its
  // chart images at the model's chart size: the baseline's texture.
  std::pair<std::string, std::vector<cv::Mat>> nearest_training_texture(const cv::Mat& input, int camera) {
    auto [it, added] = training_features.try_emplace(camera);
    if (added) {
      std::vector<cv::Mat> views;
      for (const std::string& name : model.shapes()) views.push_back(true_view(name, camera));
      it->second = features_of(views);
    }
    const torch::Tensor distance = (it->second - features_of({input})).abs().sum(1);
    const std::string& name = model.shapes()[static_cast<size_t>(distance.argmin().item<int64_t>())];
    std::vector<cv::Mat> charts;
    for (int k = 0; k < model.layout().charts; ++k) {
      charts.push_back(read_chart_image(options.exports / name / texture::chart_image_name(k), model.layout().chart_size));
    }
    return {name, charts};
  }

  const SvrEvalOptions& options;
  const SvrModel model;
  const texture::SurfaceMapper mapper;
  const texture::ChartFrames frames;
  const std::vector<texture::Camera> cameras;
  const synth::FeatureExtractor features;
  std::map<int, torch::Tensor> training_features;  // per input camera, [training shapes, kFeatureDim]
};

std::vector<std::string> measured_shapes(const SvrEvalOptions& o, const SvrModel& model, const fs::path& dataset) {
  std::vector<std::string> all;
  for (const geometry::ManifestEntry& entry : geometry::read_manifest(dataset)) all.push_back(entry.name);
  const std::string problem = unknown_name_message(o.shapes, all, "shape", "the shapes of " + dataset.string());
  if (!problem.empty()) throw SvrError(problem);
  if (!o.shapes.empty()) return o.shapes;
  std::vector<std::string> held_out;
  for (const std::string& name : all) {
    if (std::find(model.shapes().begin(), model.shapes().end(), name) == model.shapes().end()) held_out.push_back(name);
  }
  if (held_out.empty()) {
    throw SvrError(o.model.string() + ": trained on every shape of " + dataset.string() +
                   ", so none is left to measure on (train with --exclude, or name --shapes)");
  }
  return held_out;
}

// Image scores of `rendered` against `truth`, one view each; feature L1 from their feature rows.
SvrViewScore view_score(const cv::Mat& rendered, const cv::Mat& truth, const torch::Tensor& rendered_features,
                        const torch::Tensor& true_features) {
  return {eval::ssim(rendered, truth), (rendered_features - true_features).abs().mean().item<double>(),
          eval::silhouette_iou(rendered, truth)};
}

// The score from camera `same` and the mean over the other cameras.
std::pair<SvrViewScore, SvrViewScore> same_and_other(const std::vector<cv::Mat>& rendered, const std::vector<cv::Mat>& truth,
                                                     const torch::Tensor& true_features, const Evaluation& e, int same) {
  const torch::Tensor rendered_features = e.features_of(rendered);
  SvrViewScore first, others;
  for (size_t c = 0; c < rendered.size(); ++c) {
    const SvrViewScore s = view_score(rendered[c], truth[c], rendered_features[c], true_features[c]);
    if (static_cast<int>(c) == same) {
      first = s;
      continue;
    }
    others.ssim += s.ssim;
    others.feature_l1 += s.feature_l1;
    others.silhouette_iou += s.silhouette_iou;
  }
  const double n = std::max<double>(1, static_cast<double>(rendered.size()) - 1);
  others = {others.ssim / n, others.feature_l1 / n, others.silhouette_iou / n};
  return {first, others};
}

Eigen::MatrixXd surface_points(const geometry::Mesh& mesh, int count, std::uint64_t seed) {
  return geometry::sample_surface(mesh, count, seed).points.cast<double>();
}

SvrCase measure(Evaluation& e, const std::string& name, int input, const geometry::Mesh& true_mesh,
                const std::vector<cv::Mat>& truth, const torch::Tensor& true_features) {
  const SvrEvalOptions& o = e.options;
  SvrCase c;
  c.name = name;
  c.input = input;
  const SvrPrediction prediction = e.model.predict(input_image(truth[input], e.model.layout().image_size, e.view_file(name, input).string()));
  const geometry::Mesh mesh = predicted_mesh(e.model, prediction.code, o.resolution);
  std::vector<cv::Mat> charts;
  std::tie(c.nearest, charts) = e.nearest_training_texture(truth[input], input);
  std::vector<cv::Mat> predicted, baseline;
  if (mesh.F.rows() == 0) {
    for (size_t k = 0; k < truth.size(); ++k) predicted.push_back(e.render(mesh, static_cast<int>(k)));
    baseline = predicted;
    c.chamfer = std::numeric_limits<double>::infinity();
  } else {
    const texture::AlignedUvs uvs = texture::align_uvs(e.mapper, e.frames, prediction.code, mesh, o.texture);
    const geometry::Mesh predicted_shape = dressed_shape(mesh, uvs, prediction.charts).mesh;
    const geometry::Mesh baseline_shape = dressed_shape(mesh, uvs, charts).mesh;
    for (size_t k = 0; k < truth.size(); ++k) {
      predicted.push_back(e.render(predicted_shape, static_cast<int>(k)));
      baseline.push_back(e.render(baseline_shape, static_cast<int>(k)));
    }
    c.chamfer = eval::chamfer_distance(surface_points(mesh, o.chamfer_points, o.seed),
                                       surface_points(true_mesh, o.chamfer_points, o.seed));
  }
  std::tie(c.same, c.other) = same_and_other(predicted, truth, true_features, e, input);
  std::tie(c.baseline_same, c.baseline_other) = same_and_other(baseline, truth, true_features, e, input);
  // The two other cameras of the sheet: a third and two thirds of the way round the list.
  const int count = static_cast<int>(truth.size());
  c.sheet = {truth[input]};
  for (int step : {count / 3, 2 * count / 3}) {
    const int k = (input + std::max(1, step)) % count;
    c.sheet.push_back(predicted[k]);
    c.sheet.push_back(truth[k]);
  }
  return c;
}

}  // namespace

std::vector<SvrCase> evaluate_svr(const SvrEvalOptions& o, const std::function<void(const std::string&)>& message) {
  check_occupancy_resolution(o.resolution);
  if (o.chamfer_points < 1) throw SvrError("the Chamfer distance needs at least one point per surface");
  return rethrown_as_svr_error([&] {
    Evaluation e(o);
    check_model_fits_run(e.model, o.model, e.mapper, o.run);
    for (int input : o.inputs) {
      if (input < 0 || input >= static_cast<int>(e.cameras.size())) {
        throw SvrError("input camera " + std::to_string(input) + " is not one of the " + std::to_string(e.cameras.size()) +
                       " cameras of " + (o.views / "cameras.json").string());
      }
    }
    if (o.inputs.empty()) throw SvrError("no input cameras to measure from");
    const fs::path dataset = e.mapper.dataset();
    const std::vector<std::string> shapes = measured_shapes(o, e.model, dataset);
    std::vector<SvrCase> cases;
    for (size_t i = 0; i < shapes.size(); ++i) {
      const std::string& name = shapes[i];
      const geometry::Mesh true_mesh = geometry::load_shape_mesh(
          geometry::read_shape(geometry::shape_file(dataset, name)),
          [&](const std::string& w) { if (message) message(name + ": " + w); });
      std::vector<cv::Mat> truth;
      for (size_t k = 0; k < e.cameras.size(); ++k) truth.push_back(e.true_view(name, static_cast<int>(k)));
      const torch::Tensor true_features = e.features_of(truth);
      for (int input : o.inputs) {
        cases.push_back(measure(e, name, input, true_mesh, truth, true_features));
        const SvrCase& c = cases.back();
        if (message) {
          char line[320];
          std::snprintf(line, sizeof line,
                        "%zu/%zu %s camera %d: SSIM %.3f (baseline %.3f, nearest %s), other views %.3f (%.3f), "
                        "silhouette IoU %.3f, Chamfer %.4f",
                        i + 1, shapes.size(), name.c_str(), input, c.same.ssim, c.baseline_same.ssim, c.nearest.c_str(),
                        c.other.ssim, c.baseline_other.ssim, c.other.silhouette_iou, c.chamfer);
          message(line);
        }
      }
    }
    return cases;
  });
}

std::string svr_markdown(const std::vector<SvrCase>& cases) {
  if (cases.empty()) return "No cases measured.\n";
  const double n = static_cast<double>(cases.size());
  auto mean = [&](auto field) {
    double sum = 0;
    for (const SvrCase& c : cases) sum += field(c);
    return sum / n;
  };
  std::string text = "| measure (" + std::to_string(cases.size()) + " input views) | prediction | nearest-texture baseline |\n"
                     "|---|---|---|\n";
  auto row = [&](const std::string& what, double prediction, double baseline) {
    char line[200];
    std::snprintf(line, sizeof line, "| %s | %.3f | %.3f |\n", what.c_str(), prediction, baseline);
    text += line;
  };
  row("SSIM, input view (higher is better)", mean([](const SvrCase& c) { return c.same.ssim; }),
      mean([](const SvrCase& c) { return c.baseline_same.ssim; }));
  row("SSIM, other views", mean([](const SvrCase& c) { return c.other.ssim; }),
      mean([](const SvrCase& c) { return c.baseline_other.ssim; }));
  row("feature L1, input view (lower is better)", mean([](const SvrCase& c) { return c.same.feature_l1; }),
      mean([](const SvrCase& c) { return c.baseline_same.feature_l1; }));
  row("feature L1, other views", mean([](const SvrCase& c) { return c.other.feature_l1; }),
      mean([](const SvrCase& c) { return c.baseline_other.feature_l1; }));
  char line[200];
  std::snprintf(line, sizeof line,
                "\nShape (the baseline shares it): silhouette IoU %.3f in the input view, %.3f in the others; "
                "Chamfer distance %.4f (unit cube).\n",
                mean([](const SvrCase& c) { return c.same.silhouette_iou; }),
                mean([](const SvrCase& c) { return c.other.silhouette_iou; }), mean([](const SvrCase& c) { return c.chamfer; }));
  return text + line;
}

cv::Mat svr_sheet(const std::vector<SvrCase>& cases, int cell) {
  std::vector<std::vector<cv::Mat>> rows;
  std::vector<std::string> labels;
  for (const SvrCase& c : cases) {
    std::vector<cv::Mat> row;
    for (const cv::Mat& view : c.sheet) {
      cv::Mat resized;
      cv::resize(eval::over_white(view), resized, cv::Size(cell, cell), 0, 0, cv::INTER_AREA);
      row.push_back(resized);
    }
    rows.push_back(row);
    labels.push_back(c.name + " cam " + std::to_string(c.input));
  }
  return texture::contact_sheet(rows, labels, {"input", "predicted", "true", "predicted", "true"});
}

}  // namespace auvnet::svr
