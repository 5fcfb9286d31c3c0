// Names and axes given to the post-processing of a run: checked before any long work, and the
// axes of new meshes honoured.
#include <gtest/gtest.h>

#include "auvnet/eval/error.h"
#include "auvnet/eval/eval_run.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/frame.h"
#include "auvnet/learn/io/fit.h"
#include "auvnet/texture/chart_frames.h"
#include "auvnet/texture/error.h"
#include "auvnet/texture/export_run.h"
#include "auvnet/texture/new_shapes.h"
#include "auvnet/texture/surface_mapper.h"
#include "auvnet/learn/io/trained_model.h"
#include "auvnet/learn/io/training_set_file.h"
#include "auvnet/texture/transfer.h"
#include "message_of.h"
#include "test_meshes.h"
#include "tiny_preset.h"

namespace fs = std::filesystem;
namespace geo = auvnet::geometry;
namespace texture = auvnet::texture;
namespace eval = auvnet::eval;
namespace learn = auvnet::learn;
using auvnet::test::message_of;

namespace {

// Where the rotation of a shape's source -> normalised transform sends `axis`, as a unit vector.
Eigen::Vector3d normalised_direction(const fs::path& file, const Eigen::Vector3d& axis) {
  return (geo::read_shape(file).transform.topLeftCorner<3, 3>() * axis).normalized();
}

// One epoch's fit of `mesh` to `run` into `out`, with small chart images.
texture::NewShapesOptions one_epoch_fit(const fs::path& run, const fs::path& mesh, const fs::path& out) {
  texture::NewShapesOptions fitting;
  fitting.meshes = {mesh};
  fitting.run = run;
  fitting.out = out;
  fitting.epochs = 1;
  fitting.texture.size = 32;
  return fitting;
}

}  // namespace

TEST(TransferNames, AnUnexportedNameIsReportedWithTheExportedOnes) {
  auvnet::test::ScratchDir dir;
  auvnet::test::write_file(dir / "B/model.obj", "");
  auvnet::test::write_file(dir / "A/model.obj", "");
  auvnet::test::write_file(dir / "not-a-shape/readme.txt", "");
  EXPECT_EQ(texture::exported_shapes(dir.path()), (std::vector<std::string>{"A", "B"}));
  EXPECT_NO_THROW(texture::check_exported(dir.path(), {"B", "A"}, "--texture"));
  const std::string message = message_of<texture::TextureError>([&] { texture::check_exported(dir.path(), {"A", "RG"}, "--texture"); });
  EXPECT_NE(message.find("--texture shape 'RG'"), std::string::npos) << message;
  EXPECT_NE(message.find("the names there: A, B"), std::string::npos) << message;
  EXPECT_THROW(texture::transfer_grid(dir.path(), {"A"}, {"not-a-shape"}), texture::TextureError);
}

TEST(NewShapes, NamesAreCheckedBeforeTheChartFramesAndNewMeshesKeepTheAxesGiven) {
  auvnet::test::ScratchDir dir;
  const fs::path run = auvnet::test::fit_tiny_run(dir);  // two boxes, long and tall, +y up, +x front

  // An unknown --shapes name stops the export before the chart frames are fitted.
  texture::ExportOptions exporting;
  exporting.run = run;
  exporting.out = dir / "export";
  exporting.shapes = {"tall", "wide"};
  std::string message = message_of<texture::TextureError>([&] { texture::export_run(exporting, {}); });
  EXPECT_NE(message.find("shape 'wide'"), std::string::npos) << message;
  EXPECT_NE(message.find("the names there: long, tall"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(texture::chart_frames_file(run)));

  // auv-eval's --shapes and --exemplars, against the shapes that have a label file.
  for (const std::string name : {"long", "tall"}) {
    auvnet::test::write_file(dir / "labels" / (name + ".json"), R"({"part_names": ["box"], "point_labels": [0]})");
  }
  eval::EvalOptions evaluating;
  evaluating.run = run;
  evaluating.labels_dir = dir / "labels";
  evaluating.shapes = {"long", "wide"};
  message = message_of<eval::EvalError>([&] { eval::evaluate_run(evaluating, {}); });
  EXPECT_NE(message.find("shape 'wide'"), std::string::npos) << message;
  EXPECT_NE(message.find("the names there: long, tall"), std::string::npos) << message;
  evaluating.shapes = {};
  evaluating.exemplars = {"tall", "RG"};
  message = message_of<eval::EvalError>([&] { eval::evaluate_run(evaluating, {}); });
  EXPECT_NE(message.find("exemplar 'RG'"), std::string::npos) << message;
  EXPECT_NE(message.find("long, tall"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(texture::chart_frames_file(run)));

  // A box written with +z as its front (and +y up): given those axes, its +z lands where the
  // training shapes' +x (their front) does.
  auvnet::test::write_plain_obj(dir / "new/deep.obj", auvnet::test::box({0, 0, 0}, {1, 1, 3}));
  texture::NewShapesOptions fitting = one_epoch_fit(run, dir / "new/deep.obj", dir / "new-fit");
  fitting.source = geo::make_frame("+y", "+z");
  const texture::NewShapesReport report = texture::fit_new_shapes(fitting, {});
  ASSERT_EQ(report.names, std::vector<std::string>{"deep"});
  const Eigen::Vector3d front_of_run = normalised_direction(geo::shape_file(dir / "data", "long"), Eigen::Vector3d::UnitX());
  const Eigen::Vector3d front_of_new =
      normalised_direction(geo::shape_file(fitting.out / "dataset", "deep"), Eigen::Vector3d::UnitZ());
  EXPECT_LT((front_of_new - front_of_run).norm(), 1e-9) << front_of_new.transpose() << " vs " << front_of_run.transpose();
  EXPECT_TRUE(fs::exists(fitting.out / "export" / "deep" / "model.obj"));
}

// A new mesh that is a training shape again (the long box under another name, so its points are
// drawn anew): in the fit, which trained on both, it must land where the training shape does, in
// its code and in the charts and coordinates of its points, much nearer than the other training
// shape does. (Not where the run put the training shape: one epoch of the tiny run's fit moves
// the whole map by more than the span of its chart frames, which are 0.03 wide in raw UV.)
TEST(NewShapes, ATrainingShapeFittedAgainLandsWhereTheTrainingShapeDoes) {
  auvnet::test::ScratchDir dir;
  const fs::path run = auvnet::test::fit_tiny_run(dir);
  fs::create_directories(dir / "new");
  fs::copy_file(dir / "in/long.obj", dir / "new/long-again.obj");
  const texture::NewShapesOptions fitting = one_epoch_fit(run, dir / "new/long-again.obj", dir / "new-fit");
  ASSERT_EQ(texture::fit_new_shapes(fitting, {}).names, std::vector<std::string>{"long-again"});
  const fs::path fit = fitting.out / "fit";

  const geo::ShapeRecord trained = geo::read_shape(geo::shape_file(dir / "data", "long"));
  const geo::ShapeRecord again = geo::read_shape(geo::shape_file(fitting.out / "dataset", "long-again"));
  const geo::ShapeRecord tall = geo::read_shape(geo::shape_file(dir / "data", "tall"));
  EXPECT_TRUE(again.transform.isApprox(trained.transform, 1e-12));  // normalised alike

  // The fit's encoder: the code of the mesh again next to the training shape's. (Not next to the
  // run's code of it: one epoch moves the tiny run's codes by more than the two boxes' apart.)
  learn::TrainedModel model = learn::load_trained_model(fit);
  torch::NoGradGuard no_grad;
  const auto code = [&](const geo::ShapeRecord& record) { return model.model->encode(learn::to_training_shape(record).voxels).z; };
  const double code_moved = (code(again) - code(trained)).norm().item<double>();
  const double code_other = (code(tall) - code(trained)).norm().item<double>();

  // The training shape's points through the fit under each code, in the run's chart frames.
  const texture::ChartFrames frames = texture::read_chart_frames(texture::chart_frames_file(fit));
  const texture::ChartFrames run_frames = texture::run_chart_frames(texture::SurfaceMapper(run), run);
  ASSERT_EQ(frames.charts(), run_frames.charts());
  for (int k = 0; k < frames.charts(); ++k) {  // the run's frames, not ones of the fit's own
    EXPECT_EQ(frames.lo[k], run_frames.lo[k]) << k;
    EXPECT_EQ(frames.hi[k], run_frames.hi[k]) << k;
  }
  const Eigen::MatrixXd points = trained.cloud.points.cast<double>(), normals = trained.cloud.normals.cast<double>();
  const texture::SurfaceMapper fitted(fit);
  const auto in_texture = [&](const geo::ShapeRecord& record) {
    const texture::SurfaceMaps maps = fitted.map(record.voxels, points, normals);
    const Eigen::VectorXi chart = texture::chart_of(maps.masks);
    Eigen::MatrixXd tex(maps.uv.rows(), 2);
    for (Eigen::Index i = 0; i < tex.rows(); ++i) tex.row(i) = frames.to_texture(chart[i], maps.uv.row(i).transpose()).transpose();
    return std::make_pair(chart, tex);
  };
  const auto [chart, tex] = in_texture(trained);
  const auto [chart_again, tex_again] = in_texture(again);
  const auto [chart_tall, tex_tall] = in_texture(tall);
  const double same_chart = (chart.array() == chart_again.array()).cast<double>().mean();
  const double moved = (tex_again - tex).rowwise().norm().mean(), other = (tex_tall - tex).rowwise().norm().mean();
  std::printf("code moved %.5f (the tall box's %.5f); same chart %.4f; points moved %.5f (under the tall box's code %.5f)\n",
              code_moved, code_other, same_chart, moved, other);
  EXPECT_LT(code_moved, 0.25 * code_other);
  EXPECT_GT(same_chart, 0.95);
  EXPECT_LT(moved, 0.25 * other);
}
