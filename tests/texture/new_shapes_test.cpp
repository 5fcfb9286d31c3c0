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
#include "auvnet/texture/transfer.h"
#include "message_of.h"
#include "test_meshes.h"
#include "tiny_preset.h"

namespace fs = std::filesystem;
namespace geo = auvnet::geometry;
namespace texture = auvnet::texture;
namespace eval = auvnet::eval;
using auvnet::test::message_of;

namespace {

// DIR/run: the tiny preset trained on DIR/data (two boxes, "long" and "tall", +y up, +x front).
fs::path tiny_run(const auvnet::test::ScratchDir& dir) {
  const auvnet::learn::FitOptions run = auvnet::test::write_tiny_run_inputs(dir);
  if (auvnet::learn::fit(run, {}) != auvnet::learn::FitResult::finished) throw std::runtime_error("tiny run failed");
  return run.run;
}

// Where the rotation of a shape's source -> normalised transform sends `axis`, as a unit vector.
Eigen::Vector3d normalised_direction(const fs::path& file, const Eigen::Vector3d& axis) {
  return (geo::read_shape(file).transform.topLeftCorner<3, 3>() * axis).normalized();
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
  const fs::path run = tiny_run(dir);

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
  texture::NewShapesOptions fitting;
  fitting.meshes = {dir / "new/deep.obj"};
  fitting.run = run;
  fitting.out = dir / "new-fit";
  fitting.epochs = 1;
  fitting.texture.size = 32;
  fitting.source = geo::make_frame("+y", "+z");
  const texture::NewShapesReport report = texture::fit_new_shapes(fitting, {});
  ASSERT_EQ(report.names, std::vector<std::string>{"deep"});
  const Eigen::Vector3d front_of_run = normalised_direction(geo::shape_file(dir / "data", "long"), Eigen::Vector3d::UnitX());
  const Eigen::Vector3d front_of_new =
      normalised_direction(geo::shape_file(fitting.out / "dataset", "deep"), Eigen::Vector3d::UnitZ());
  EXPECT_LT((front_of_new - front_of_run).norm(), 1e-9) << front_of_new.transpose() << " vs " << front_of_run.transpose();
  EXPECT_TRUE(fs::exists(fitting.out / "export" / "deep" / "model.obj"));
}
