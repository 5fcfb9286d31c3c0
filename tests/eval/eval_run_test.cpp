// auv-eval's figures on the tiny run (two boxes, each labelled "top" on its +y side and "sides"
// elsewhere): what each shape's evaluation holds against the geometry it came from, and the
// report's tables against the per-exemplar scores they summarise.
#include "auvnet/eval/eval_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "auvnet/eval/error.h"
#include "auvnet/eval/uv_distortion.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/texture/chart_frames.h"
#include "tiny_preset.h"

namespace fs = std::filesystem;
namespace geo = auvnet::geometry;

namespace auvnet::eval {
namespace {

// The box's faces in write_plain_obj's order (test::box): faces 6 and 7 are its y = hi side.
void write_box_labels(const fs::path& file) {
  test::write_file(file, R"({"part_names": ["top", "sides"], "face_labels": [1, 1, 1, 1, 1, 1, 0, 0, 1, 1, 1, 1]})");
}

struct TinyLabelledRun {
  test::ScratchDir dir;
  fs::path run;
};

// One fit per test process; DIR/labels/NAME.json for both boxes.
const TinyLabelledRun& tiny_labelled_run() {
  static const TinyLabelledRun* made = [] {
    auto* tiny = new TinyLabelledRun;
    tiny->run = test::fit_tiny_run(tiny->dir);
    for (const std::string name : {"long", "tall"}) write_box_labels(tiny->dir / "labels" / (name + ".json"));
    return tiny;
  }();
  return *made;
}

ShapeEvalOptions small_evaluation() {
  ShapeEvalOptions options;
  options.points = 500;  // of the 2000 stored
  options.seed = 3;
  options.label_size = 64;
  options.overlap_resolution = 32;
  return options;
}

// The flipped share of a mesh's area by its definition (uv_distortion.h): faces whose UV
// orientation is against the UV-area-weighted prevailing one of their chart.
double flipped_share_of(const geo::Mesh& mesh) {
  std::vector<double> chart_signed(static_cast<size_t>(mesh.FM.maxCoeff() + 1), 0.0);
  Eigen::VectorXd signed_area(mesh.F.rows()), area(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::RowVector2d a = mesh.UV.row(mesh.FUV(f, 0)), b = mesh.UV.row(mesh.FUV(f, 1)), c = mesh.UV.row(mesh.FUV(f, 2));
    signed_area[f] = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    chart_signed[static_cast<size_t>(mesh.FM[f])] += signed_area[f];
    const Eigen::Vector3d p = mesh.V.row(mesh.F(f, 0)), q = mesh.V.row(mesh.F(f, 1)), r = mesh.V.row(mesh.F(f, 2));
    area[f] = 0.5 * (q - p).cross(r - p).norm();
  }
  double flipped = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    if ((signed_area[f] > 0) != (chart_signed[static_cast<size_t>(mesh.FM[f])] > 0)) flipped += area[f];
  return flipped / area.sum();
}

TEST(EvaluateShape, TruthFollowsTheLabelledFacesAndTheUvFiguresAreThoseOfTheAlignedMesh) {
  const TinyLabelledRun& tiny = tiny_labelled_run();
  const texture::SurfaceMapper mapper(tiny.run);
  const texture::ChartFrames frames = texture::run_chart_frames(mapper, tiny.run);
  ShapeEvalOptions options = small_evaluation();
  options.fold_free = false;  // the raw learned UVs: flips the figure must find
  const fs::path file = geo::shape_file(tiny.dir / "data", "long"), labels = tiny.dir / "labels/long.json";
  const ShapeEval shape = evaluate_shape(mapper, frames, file, labels, options, true, {});
  EXPECT_EQ(shape.name, "long");
  EXPECT_EQ(shape.part_names, (std::vector<std::string>{"top", "sides"}));
  EXPECT_EQ(shape.faces, 12);
  EXPECT_EQ(shape.matched_faces, 12);
  ASSERT_EQ(shape.points.rows(), 500);

  // Each point's truth is its face's label: "top" exactly on the highest side. The 3 x 1 x 1 box's
  // top is 3 of its 14 units of area, and the points are area-weighted: about 107 of 500 (a
  // binomial spread of 9; 35 is four of them).
  const double top_y = shape.aligned.mesh.V.col(1).maxCoeff();
  long on_top = 0;
  for (Eigen::Index i = 0; i < shape.points.rows(); ++i) {
    const bool top = std::abs(shape.points(i, 1) - top_y) < 1e-5;
    EXPECT_EQ(shape.truth[i], top ? 0 : 1) << "point " << i << " at " << shape.points.row(i);
    on_top += top;
  }
  EXPECT_NEAR(double(on_top), 500.0 * 3 / 14, 35);
  // The exemplar's face labels, by each face's side.
  const geo::Mesh& mesh = shape.aligned.mesh;
  ASSERT_EQ(shape.face_labels.size(), mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const double y = (mesh.V(mesh.F(f, 0), 1) + mesh.V(mesh.F(f, 1), 1) + mesh.V(mesh.F(f, 2), 1)) / 3;
    EXPECT_EQ(shape.face_labels[f], std::abs(y - top_y) < 1e-9 ? 0 : 1) << "face " << f;
  }
  for (Eigen::Index i = 0; i < shape.points.rows(); ++i) {
    ASSERT_TRUE(shape.learned_chart[i] == 0 || shape.learned_chart[i] == 1) << i;
    ASSERT_TRUE((shape.learned_tex.row(i).array() >= 0).all() && (shape.learned_tex.row(i).array() <= 1).all()) << i;
  }

  // The flipped area is that of the aligned mesh's raw UVs, by the definition; the tiny run's map
  // folds, so the share is not 0. Utilisation: the covered texels of each chart image.
  EXPECT_NEAR(shape.quality.flipped_share, flipped_share_of(mesh), 1e-12);
  EXPECT_GT(shape.quality.flipped_share, 0.0);
  ASSERT_EQ(shape.quality.utilisation_per_chart.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const cv::Mat& face = shape.aligned.charts[k].face;
    EXPECT_DOUBLE_EQ(shape.quality.utilisation_per_chart[k], cv::countNonZero(face >= 0) / double(face.total())) << k;
  }
  EXPECT_GE(shape.quality.overlap, 0.0);
  EXPECT_LE(shape.quality.overlap, 1.0);

  // The same seed draws the same points; another seed others. The fold-free charts, as auv-export
  // writes them by default, have nothing flipped or collapsed.
  const ShapeEval again = evaluate_shape(mapper, frames, file, labels, options, false, {});
  EXPECT_EQ(again.points, shape.points);
  EXPECT_EQ(again.truth, shape.truth);
  options.seed = 4;
  options.fold_free = true;
  const ShapeEval other = evaluate_shape(mapper, frames, file, labels, options, false, {});
  EXPECT_NE(other.points, shape.points);
  EXPECT_EQ(other.quality.flipped_share, 0.0);
  EXPECT_EQ(other.quality.collapsed_share, 0.0);
}

// Mean and sample spread of two values, as the tables print them.
std::string cell(double a, double b) {
  char text[64];
  std::snprintf(text, sizeof text, " %.3f ± %.3f |", 0.5 * (a + b), std::abs(a - b) / std::sqrt(2.0));
  return text;
}

TEST(EvaluateRun, EachShapeIsEvaluatedOnceAndTheTablesHoldTheExemplarsScores) {
  const TinyLabelledRun& tiny = tiny_labelled_run();
  EvalOptions options;
  options.run = tiny.run;
  options.labels_dir = tiny.dir / "labels";
  options.exemplars = {"long", "tall"};
  options.shape = small_evaluation();
  std::vector<std::string> shapes_seen;
  EvalCallbacks callbacks;
  callbacks.on_shape = [&](const std::string& name, size_t done, size_t total) {
    shapes_seen.push_back(name + " " + std::to_string(done) + "/" + std::to_string(total));
  };
  const EvalReport report = evaluate_run(options, callbacks);
  EXPECT_EQ(shapes_seen, (std::vector<std::string>{"long 1/2", "tall 2/2"}));
  EXPECT_EQ(report.part_names, (std::vector<std::string>{"top", "sides"}));
  ASSERT_EQ(report.shapes.size(), 2u);
  for (const ShapeSummary& s : report.shapes) {
    EXPECT_EQ(s.faces, 12) << s.name;
    EXPECT_EQ(s.matched_faces, 12) << s.name;
  }

  // Each exemplar scores the one other shape: its mean is that shape's, every figure an IoU.
  ASSERT_EQ(report.exemplars.size(), 2u);
  EXPECT_EQ(report.exemplars[0].exemplar, "long");
  const size_t methods = std::size(kMethods);
  for (const ExemplarScores& e : report.exemplars) {
    ASSERT_EQ(e.mean.size(), methods);
    for (size_t m = 0; m < methods; ++m) {
      ASSERT_EQ(e.shape_mean[m].size(), 1u) << e.exemplar;
      EXPECT_EQ(e.mean[m], e.shape_mean[m][0]) << e.exemplar;
      for (double iou : e.part_mean[m]) {
        EXPECT_GE(iou, 0.0) << e.exemplar;
        EXPECT_LE(iou, 1.0) << e.exemplar;
      }
    }
  }

  // The first table: per method, each part's mean over the two exemplars and its spread, then the
  // mean IoU; the per-exemplar table lists each exemplar's means.
  const std::string md = report_markdown(report);
  const ExemplarScores &a = report.exemplars[0], &b = report.exemplars[1];
  for (size_t m = 0; m < methods; ++m) {
    std::string row = "| " + method_name(kMethods[m]) + " |";
    for (size_t p = 0; p < 2; ++p) row += cell(a.part_mean[m][p], b.part_mean[m][p]);
    row += cell(a.mean[m], b.mean[m]) + "\n";
    EXPECT_NE(md.find(row), std::string::npos) << row << "\nnot in\n" << md;
  }
  EXPECT_NE(md.find("UV quality of the aligned meshes (2 shapes;"), std::string::npos) << md;

  // The JSON holds the same figures.
  write_report_json(tiny.dir / "report.json", report);
  const nlohmann::json json = nlohmann::json::parse(test::read_file(tiny.dir / "report.json"));
  ASSERT_EQ(json["exemplars"].size(), 2u);
  for (size_t m = 0; m < methods; ++m) {
    EXPECT_DOUBLE_EQ(json["exemplars"][1]["mean"][m].get<double>(), b.mean[m]);
    EXPECT_DOUBLE_EQ(json["exemplars"][0]["part_mean"][m][0].get<double>(), a.part_mean[m][0]);
  }
  EXPECT_EQ(json["shapes"][1]["name"], "tall");
}

TEST(EvaluateRun, AShapeThatCannotBeEvaluatedIsLeftOutAndTheOthersAreScored) {
  // Three boxes mapped by the tiny run's encoder; the third's label file is damaged.
  const TinyLabelledRun& tiny = tiny_labelled_run();
  const test::ScratchDir dir;
  test::write_plain_obj(dir / "in/long.obj", test::box({0, 0, 0}, {3, 1, 1}));
  test::write_plain_obj(dir / "in/tall.obj", test::box({0, 0, 0}, {2, 1, 2}));
  test::write_plain_obj(dir / "in/wide.obj", test::box({0, 0, 0}, {2, 1, 3}));
  test::preprocess_for_tiny_preset(dir / "in", dir / "data");
  for (const std::string name : {"long", "tall"}) write_box_labels(dir / "labels" / (name + ".json"));
  test::write_file(dir / "labels/wide.json", R"({"part_names": ["top", "sides"], "face_labels": [1, 1)");
  EvalOptions options;
  options.run = tiny.run;
  options.dataset = dir / "data";
  options.labels_dir = dir / "labels";
  options.exemplars = {"long"};
  options.shape = small_evaluation();
  std::vector<std::string> messages;
  EvalCallbacks callbacks;
  callbacks.message = [&](const std::string& text) { messages.push_back(text); };
  const EvalReport report = evaluate_run(options, callbacks);
  ASSERT_EQ(report.failed.size(), 1u);
  EXPECT_EQ(report.failed[0].name, "wide");
  EXPECT_NE(report.failed[0].reason.find("wide.json"), std::string::npos) << report.failed[0].reason;
  ASSERT_EQ(report.shapes.size(), 2u);
  ASSERT_EQ(report.exemplars.size(), 1u);
  for (const auto& values : report.exemplars[0].shape_mean) EXPECT_EQ(values.size(), 1u);  // tall alone
  EXPECT_NE(report_markdown(report).find("- wide: "), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(report_json(report))["failed"][0]["name"], "wide");
  // The shares of the points per chart sum to 1 on every shape.
  for (const ShapeSummary& s : report.shapes) {
    double sum = 0;
    for (double share : s.quality.point_share_per_chart) sum += share;
    EXPECT_NEAR(sum, 1.0, 1e-9) << s.name;
  }

  // With the exemplar's own labels damaged too, one shape is left: no evaluation, and the error says why.
  test::write_file(dir / "labels/long.json", "{");
  try {
    evaluate_run(options, callbacks);
    ADD_FAILURE() << "expected EvalError";
  } catch (const EvalError& e) {
    EXPECT_NE(std::string(e.what()).find("fewer than two"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace auvnet::eval
