#pragma once
// auv-eval: a trained run's one-shot segmentation scores (against both baselines) and the UV
// quality of its aligned meshes, over every labelled shape of a dataset.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "auvnet/eval/one_shot.h"
#include "auvnet/eval/shape_eval.h"

namespace auvnet::eval {

struct EvalOptions {
  std::filesystem::path run;
  std::filesystem::path dataset;   // empty: the run's
  // Where each shape's labels are: LABELS_DIR/NAME.json when labels_dir is set, else the file
  // `labels_name` beside the shape's source mesh (the VDrift cars' and Sweet Home 3D chairs' parts.json).
  std::filesystem::path labels_dir;
  std::string labels_name = "parts.json";
  std::vector<std::string> exemplars;  // empty: `exemplar_count` shapes drawn with the seed
  int exemplar_count = 5;
  std::vector<std::string> shapes;     // empty: every shape of the dataset
  ShapeEvalOptions shape;
  int threads = 1;                     // LibTorch intra-op threads
  std::filesystem::path images;        // when set: each exemplar's label images as PNGs here, and
                                       // the diagnosis sheets (diagnosis.h) of the `diagnose` shapes
  std::vector<std::string> diagnose;   // empty: the first `diagnose_count` shapes that are no exemplar
  int diagnose_count = 3;
};

struct ShapeSummary {
  std::string name;
  long faces = 0, matched_faces = 0;
  UvQuality quality;
};

struct FailedShape {
  std::string name;
  std::string reason;  // the error that stopped its evaluation
};

struct EvalReport {
  std::vector<std::string> part_names;
  std::vector<ShapeSummary> shapes;
  std::vector<ExemplarScores> exemplars;
  std::vector<FailedShape> failed;  // shapes that could not be evaluated, left out of every figure
};

struct EvalCallbacks {
  std::function<void(const std::string&)> message;
  std::function<void(const std::string& shape, size_t done, size_t total)> on_shape;
};

// Throws EvalError (or a lower layer's error) for a bad run, dataset or shape name; a shape
// without a label file is left out with a message, and a shape whose evaluation fails (a
// damaged shape file, labels that do not fit its mesh) is left out and listed in `failed`, so one
// shape never takes the evaluation down. Throws when fewer than two shapes are left.
EvalReport evaluate_run(const EvalOptions& options, const EvalCallbacks& callbacks);

// The report's tables in Markdown: IoU (mean and spread over exemplars, per part and mean) for
// every method of kMethods side by side; UV quality summarised over shapes and per shape.
std::string report_markdown(const EvalReport& report);

// The whole report (every per-shape and per-exemplar figure) as JSON text (NaN as null), and the
// same written to `file` (auv-eval --json).
std::string report_json(const EvalReport& report);
void write_report_json(const std::filesystem::path& file, const EvalReport& report);

}  // namespace auvnet::eval
