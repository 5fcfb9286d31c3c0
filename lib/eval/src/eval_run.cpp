#include "auvnet/eval/eval_run.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "auvnet/common/names.h"
#include "auvnet/common/random.h"
#include "auvnet/eval/diagnosis.h"
#include "auvnet/eval/error.h"
#include "auvnet/eval/point_views.h"
#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/export.h"
#include "auvnet/texture/chart_frames.h"

namespace auvnet::eval {

namespace fs = std::filesystem;

namespace {

fs::path labels_file(const EvalOptions& options, const geometry::ManifestEntry& entry) {
  return options.labels_dir.empty() ? entry.source.parent_path() / options.labels_name
                                    : options.labels_dir / (entry.name + ".json");
}

// Throws EvalError naming `what`, the first of `names` not in `labelled` and every one that is.
void check_labelled(const std::vector<std::string>& names, const std::vector<std::string>& labelled, const std::string& what) {
  const std::string problem = unknown_name_message(names, labelled, what, "the labelled shapes evaluated");
  if (!problem.empty()) throw EvalError(problem);
}

// The exemplars' names: as given (checked), or drawn with the seed from the labelled shapes.
std::set<std::string> choose_exemplars(const EvalOptions& options, const std::vector<std::string>& labelled) {
  check_labelled(options.exemplars, labelled, "exemplar");
  std::set<std::string> chosen(options.exemplars.begin(), options.exemplars.end());
  if (!chosen.empty()) return chosen;
  std::vector<std::string> pool = labelled;
  Random random(options.shape.seed);
  const size_t count = std::min(pool.size(), static_cast<size_t>(std::max(1, options.exemplar_count)));
  for (size_t k = 0; k < count; ++k) {
    std::swap(pool[k], pool[k + random.below(pool.size() - k)]);
    chosen.insert(pool[k]);
  }
  return chosen;
}

// Mean and sample standard deviation of the finite values.
std::pair<double, double> mean_spread(const std::vector<double>& values) {
  std::vector<double> finite;
  for (double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty()) return {NAN, NAN};
  double sum = 0;
  for (double v : finite) sum += v;
  const double mean = sum / double(finite.size());
  double squares = 0;
  for (double v : finite) squares += (v - mean) * (v - mean);
  return {mean, finite.size() > 1 ? std::sqrt(squares / double(finite.size() - 1)) : 0.0};
}

double median(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// A BGR image as a PNG, atomically.
void write_png(const fs::path& file, const cv::Mat& bgr) {
  cv::Mat rgba;
  cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
  geometry::write_png_rgba(file, rgba);
}

// DIR/EXEMPLAR-METHOD-chart-K.png: labels in fixed colours (part_colour), black where no label.
void write_label_pngs(const fs::path& dir, const std::string& exemplar, const std::string& method, const LabelImages& images) {
  for (size_t k = 0; k < images.images.size(); ++k) {
    const cv::Mat& labels = images.images[k];
    cv::Mat bgr(labels.size(), CV_8UC3, cv::Scalar(0, 0, 0));
    for (int r = 0; r < labels.rows; ++r)
      for (int c = 0; c < labels.cols; ++c)
        if (labels.at<int>(r, c) >= 0) bgr.at<cv::Vec3b>(r, c) = part_colour(labels.at<int>(r, c));
    write_png(dir / (exemplar + "-" + method + "-chart-" + std::to_string(k) + ".png"), bgr);
  }
}

// The shapes to diagnose: as given (checked), else the first `count` of `names` that are no exemplar.
std::vector<std::string> choose_diagnosed(const EvalOptions& options, const std::vector<std::string>& names,
                                          const std::set<std::string>& exemplars) {
  check_labelled(options.diagnose, names, "shape to diagnose");
  if (!options.diagnose.empty()) return options.diagnose;
  std::vector<std::string> chosen;
  for (const std::string& name : names)
    if (!exemplars.count(name) && static_cast<int>(chosen.size()) < options.diagnose_count) chosen.push_back(name);
  return chosen;
}

std::string format(const char* pattern, double a, double b = 0) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

}  // namespace

EvalReport evaluate_run(const EvalOptions& options, const EvalCallbacks& callbacks) {
  const auto say = [&](const std::string& text) {
    if (callbacks.message) callbacks.message(text);
  };
  const texture::SurfaceMapper mapper(options.run, options.threads);
  const fs::path dataset = options.dataset.empty() ? mapper.dataset() : options.dataset;
  // Every name given is checked before the chart frames are fitted and the shapes evaluated.
  std::vector<geometry::ManifestEntry> entries;
  std::vector<std::string> labelled;  // of the whole dataset: the choices for --shapes
  for (const geometry::ManifestEntry& entry : geometry::read_manifest(dataset)) {
    const bool wanted =
        options.shapes.empty() || std::find(options.shapes.begin(), options.shapes.end(), entry.name) != options.shapes.end();
    if (!fs::exists(labels_file(options, entry))) {
      if (wanted) say(entry.name + ": no label file " + labels_file(options, entry).string() + "; left out");
      continue;
    }
    labelled.push_back(entry.name);
    if (wanted) entries.push_back(entry);
  }
  const std::string unknown =
      unknown_name_message(options.shapes, labelled, "shape", "the labelled shapes of " + dataset.string());
  if (!unknown.empty()) throw EvalError(unknown);
  if (entries.size() < 2) throw EvalError(dataset.string() + ": one-shot evaluation needs at least two labelled shapes");
  std::vector<std::string> names;
  for (const auto& entry : entries) names.push_back(entry.name);
  const std::set<std::string> exemplars = choose_exemplars(options, names);
  const std::vector<std::string> diagnosed = options.images.empty() ? std::vector<std::string>{}
                                                                    : choose_diagnosed(options, names, exemplars);
  if (!fs::exists(texture::chart_frames_file(options.run))) say("fitting the chart frames on " + mapper.dataset().string());
  const texture::ChartFrames frames = texture::run_chart_frames(mapper, options.run);

  std::vector<ShapeEval> shapes;
  EvalReport report;
  for (size_t i = 0; i < entries.size(); ++i) {
    const geometry::ManifestEntry& entry = entries[i];
    try {
      shapes.push_back(evaluate_shape(mapper, frames, dataset / entry.file, labels_file(options, entry), options.shape,
                                      exemplars.count(entry.name) > 0,
                                      [&](const std::string& w) { say(entry.name + ": " + w); }));
      const ShapeEval& shape = shapes.back();
      ShapeSummary summary;
      summary.name = shape.name;
      summary.faces = shape.faces;
      summary.matched_faces = shape.matched_faces;
      summary.quality = shape.quality;
      report.shapes.push_back(summary);
    } catch (const std::exception& e) {
      report.failed.push_back({entry.name, e.what()});
      say(entry.name + ": left out: " + e.what());
    }
    if (callbacks.on_shape) callbacks.on_shape(entry.name, i + 1, entries.size());
  }
  if (shapes.size() < 2) {
    throw EvalError(dataset.string() + ": " + std::to_string(report.failed.size()) + " of " +
                    std::to_string(entries.size()) + " shapes could not be evaluated, fewer than two are left" +
                    (report.failed.empty() ? "" : " (first: " + report.failed.front().name + ": " + report.failed.front().reason + ")"));
  }
  report.part_names = shapes.front().part_names;
  const texture::ChartFrames prior_frame = prior_frames(shapes, mapper.charts());
  for (size_t i = 0; i < shapes.size(); ++i) {
    if (!exemplars.count(shapes[i].name)) continue;
    say("scoring exemplar " + shapes[i].name);
    report.exemplars.push_back(score_exemplar(shapes, i, mapper.charts(), prior_frame, options.shape.label_size));
    if (options.images.empty()) continue;
    fs::create_directories(options.images);
    const ExemplarLabels& labels = report.exemplars.back().labels;
    write_label_pngs(options.images, shapes[i].name, "learned", labels.learned);
    write_label_pngs(options.images, shapes[i].name, "prior", labels.prior);
    for (const std::string& name : diagnosed) {
      const auto target = std::find_if(shapes.begin(), shapes.end(), [&](const ShapeEval& s) { return s.name == name; });
      if (target == shapes.end() || target->name == shapes[i].name) continue;  // left out, or the exemplar itself
      write_png(options.images / ("diagnosis-" + shapes[i].name + "-to-" + name + ".png"),
                diagnosis_sheet(shapes[i], labels, *target));
    }
  }
  return report;
}

std::string report_markdown(const EvalReport& report) {
  std::string md;
  const size_t parts = report.part_names.size();
  md += "One-shot part segmentation, mean IoU over shapes (mean ± spread over " + std::to_string(report.exemplars.size()) +
        " exemplars:";
  for (const auto& e : report.exemplars) md += " " + e.exemplar;
  md += ")\n\n| method |";
  for (const auto& name : report.part_names) md += " " + name + " |";
  md += " mean IoU |\n|---|";
  for (size_t p = 0; p <= parts; ++p) md += "---|";
  md += "\n";
  for (size_t m = 0; m < std::size(kMethods); ++m) {
    md += "| " + method_name(kMethods[m]) + " |";
    for (size_t p = 0; p <= parts; ++p) {
      std::vector<double> values;
      for (const auto& e : report.exemplars) values.push_back(p < parts ? e.part_mean[m][p] : e.mean[m]);
      const auto [mean, spread] = mean_spread(values);
      md += format(" %.3f ± %.3f |", mean, spread);
    }
    md += "\n";
  }
  md += "\nPer exemplar, mean IoU over the other shapes (± spread over those shapes):\n\n| exemplar |";
  for (Method method : kMethods) md += " " + method_name(method) + " |";
  md += "\n|---|";
  for (size_t m = 0; m < std::size(kMethods); ++m) md += "---|";
  md += "\n";
  for (const auto& e : report.exemplars) {
    md += "| " + e.exemplar + " |";
    for (const auto& values : e.shape_mean) {
      const auto [mean, spread] = mean_spread(values);
      md += format(" %.3f ± %.3f |", mean, spread);
    }
    md += "\n";
  }
  md += "| all (± spread over exemplars) |";
  for (size_t m = 0; m < std::size(kMethods); ++m) {
    std::vector<double> values;
    for (const auto& e : report.exemplars) values.push_back(e.mean[m]);
    const auto [mean, spread] = mean_spread(values);
    md += format(" %.3f ± %.3f |", mean, spread);
  }
  md += "\n";
  if (!report.failed.empty()) {
    md += "\nLeft out (" + std::to_string(report.failed.size()) + " shapes that could not be evaluated):\n\n";
    for (const FailedShape& f : report.failed) md += "- " + f.name + ": " + f.reason + "\n";
  }

  // UV quality: medians (and means) over the shapes of each shape's figure.
  const size_t charts = report.shapes.empty() ? 0 : report.shapes.front().quality.utilisation_per_chart.size();
  md += "\nUV quality of the aligned meshes (" + std::to_string(report.shapes.size()) +
        " shapes; median over shapes, mean in brackets)\n\n| figure | value |\n|---|---|\n";
  const auto row = [&](const std::string& label, const std::function<double(const UvQuality&)>& get, double scale) {
    std::vector<double> values;
    for (const auto& s : report.shapes) values.push_back(get(s.quality) * scale);
    md += "| " + label + " |" + format(" %.3f (%.3f) |\n", median(values), mean_spread(values).first);
  };
  row("area distortion |ln(s1 s2)|, area-weighted mean", [](const UvQuality& q) { return q.area_mean; }, 1);
  row("area distortion, 95th percentile", [](const UvQuality& q) { return q.area_p95; }, 1);
  row("angle distortion s1/s2 - 1, area-weighted mean", [](const UvQuality& q) { return q.angle_mean; }, 1);
  row("angle distortion, 95th percentile", [](const UvQuality& q) { return q.angle_p95; }, 1);
  row("flipped faces, % of area", [](const UvQuality& q) { return q.flipped_share; }, 100);
  row("collapsed faces (zero UV area), % of area", [](const UvQuality& q) { return q.collapsed_share; }, 100);
  row("overlap, % of occupied texels", [](const UvQuality& q) { return q.overlap; }, 100);
  for (size_t k = 0; k < charts; ++k) {
    row("texel utilisation, chart " + std::to_string(k) + ", %",
        [k](const UvQuality& q) { return q.utilisation_per_chart[k]; }, 100);
  }
  for (size_t k = 0; k < charts; ++k) {
    row("points in chart " + std::to_string(k) + ", %", [k](const UvQuality& q) { return q.point_share_per_chart[k]; }, 100);
  }
  md += "\nPer shape:\n\n| shape | faces matched | area mean / p95 | angle mean / p95 | flipped % | overlap % | utilisation % "
        "| points per chart % |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : report.shapes) {
    const UvQuality& q = s.quality;
    md += "| " + s.name + " |" + format(" %.1f%% |", 100.0 * double(s.matched_faces) / double(std::max(1L, s.faces))) +
          format(" %.3f / %.3f |", q.area_mean, q.area_p95) + format(" %.3f / %.3f |", q.angle_mean, q.angle_p95) +
          format(" %.2f |", 100 * q.flipped_share) + format(" %.2f |", 100 * q.overlap);
    for (size_t k = 0; k < q.utilisation_per_chart.size(); ++k) md += format(k ? " / %.1f" : " %.1f", 100 * q.utilisation_per_chart[k]);
    md += " |";
    for (size_t k = 0; k < q.point_share_per_chart.size(); ++k) md += format(k ? " / %.1f" : " %.1f", 100 * q.point_share_per_chart[k]);
    md += " |\n";
  }
  return md;
}

std::string report_json(const EvalReport& report) {
  // NaN (a part no shape has) is written as null.
  const auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  const auto numbers = [&](const std::vector<double>& values) {
    nlohmann::json list = nlohmann::json::array();
    for (double v : values) list.push_back(number(v));
    return list;
  };
  nlohmann::json json;
  json["part_names"] = report.part_names;
  json["methods"] = nlohmann::json::array();
  for (Method method : kMethods) json["methods"].push_back(method_name(method));
  for (const auto& e : report.exemplars) {
    nlohmann::json item{{"exemplar", e.exemplar}, {"mean", numbers(e.mean)}};
    for (size_t m = 0; m < e.shape_mean.size(); ++m) {
      item["part_mean"].push_back(numbers(e.part_mean[m]));
      item["shape_mean"].push_back(numbers(e.shape_mean[m]));
    }
    json["exemplars"].push_back(item);
  }
  for (const auto& s : report.shapes) {
    const UvQuality& q = s.quality;
    json["shapes"].push_back({{"name", s.name}, {"faces", s.faces}, {"matched_faces", s.matched_faces},
                              {"area_mean", number(q.area_mean)}, {"area_p95", number(q.area_p95)},
                              {"angle_mean", number(q.angle_mean)}, {"angle_p95", number(q.angle_p95)},
                              {"flipped_share", q.flipped_share}, {"collapsed_share", q.collapsed_share},
                              {"overlap", q.overlap}, {"overlap_per_chart", numbers(q.overlap_per_chart)},
                              {"utilisation_per_chart", numbers(q.utilisation_per_chart)},
                              {"point_share_per_chart", numbers(q.point_share_per_chart)}});
  }
  json["failed"] = nlohmann::json::array();
  for (const FailedShape& f : report.failed) json["failed"].push_back({{"name", f.name}, {"reason", f.reason}});
  return json.dump(2) + "\n";
}

void write_report_json(const fs::path& file, const EvalReport& report) {
  try {
    geometry::write_text_atomically(file, report_json(report));
  } catch (const std::exception& e) {
    throw EvalError(e.what());
  }
}

}  // namespace auvnet::eval
