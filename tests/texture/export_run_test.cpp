// auv-export's library call on the tiny run: the files of each shape and their layout, the
// source frame given back, and a shape that fails reported in its own report while the others
// are written.
#include "auvnet/texture/export_run.h"

#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/import.h"
#include "auvnet/geometry/shape_mesh.h"
#include "tiny_preset.h"

namespace fs = std::filesystem;
namespace geo = auvnet::geometry;

namespace auvnet::texture {
namespace {

std::set<std::string> files_in(const fs::path& folder) {
  std::set<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

// The bounding box of a mesh's positions: lo, hi as the rows of a 2 x 3 matrix.
Eigen::Matrix<double, 2, 3> bounds(const geo::Mesh& mesh) {
  Eigen::Matrix<double, 2, 3> box;
  box.row(0) = mesh.V.colwise().minCoeff();
  box.row(1) = mesh.V.colwise().maxCoeff();
  return box;
}

TEST(ExportRun, WritesEachShapesFilesAndReportsAShapeThatFailsInItsOwnReport) {
  test::ScratchDir dir;
  const fs::path run = test::fit_tiny_run(dir);
  ExportOptions options;
  options.run = run;
  options.out = dir / "export";
  options.texture.size = 32;
  std::vector<std::string> calls;
  ExportCallbacks callbacks;
  callbacks.on_shape = [&](const ExportedShapeReport& r, size_t done, size_t total) {
    calls.push_back(r.name + " " + std::to_string(done) + "/" + std::to_string(total) + (r.failure.empty() ? "" : " failed"));
  };
  const std::vector<ExportedShapeReport> reports = export_run(options, callbacks);
  EXPECT_EQ(calls, (std::vector<std::string>{"long 1/2", "tall 2/2"}));
  ASSERT_EQ(reports.size(), 2u);
  for (const ExportedShapeReport& report : reports) {
    SCOPED_TRACE(report.name);
    EXPECT_EQ(report.failure, "");
    EXPECT_EQ(report.faces, 12);
    // At least one texture coordinate per vertex, at most one per face corner.
    EXPECT_GE(report.texture_coordinates, 8);
    EXPECT_LE(report.texture_coordinates, 36);
    const fs::path folder = options.out / report.name;
    EXPECT_EQ(files_in(folder), (std::set<std::string>{"atlas.png", "chart-0.png", "chart-1.png", "model.glb", "model.mtl",
                                                       "model.obj", "model_atlas.mtl", "model_atlas.obj"}));
    // Each chart image at the size asked for; the atlas holds the two side by side.
    EXPECT_EQ(geo::load_texture_rgba(folder / "chart-0.png").size(), cv::Size(32, 32));
    EXPECT_EQ(geo::load_texture_rgba(folder / "chart-1.png").size(), cv::Size(32, 32));
    EXPECT_EQ(geo::load_texture_rgba(folder / "atlas.png").size(), cv::Size(64, 32));
    // A binary glTF 2 whose header gives the file's own length.
    const std::string glb = test::read_file(folder / "model.glb");
    ASSERT_GE(glb.size(), 12u);
    uint32_t version = 0, length = 0;
    std::memcpy(&version, glb.data() + 4, 4);
    std::memcpy(&length, glb.data() + 8, 4);
    EXPECT_EQ(glb.substr(0, 4), "glTF");
    EXPECT_EQ(version, 2u);
    EXPECT_EQ(length, glb.size());
    // The OBJ: the shape's faces in the normalised frame (where the dataset's mesh is), a
    // material per chart its faces use, texture coordinates in their image (the fold-free step
    // keeps them inside by a penalty, not a bound: the tiny run's tall box reaches 1.005).
    const geo::Mesh obj = geo::load_mesh(folder / "model.obj");
    EXPECT_EQ(obj.F.rows(), 12);
    EXPECT_GE(obj.materials.size(), 1u);
    EXPECT_LE(obj.materials.size(), 2u);
    for (const geo::Material& material : obj.materials) {
      const std::string image = material.texture_path.filename().string();
      EXPECT_TRUE(image == "chart-0.png" || image == "chart-1.png") << image;
    }
    EXPECT_GE(obj.UV.minCoeff(), -0.01);
    EXPECT_LE(obj.UV.maxCoeff(), 1.01);
    const geo::Mesh normalised = geo::load_shape_mesh(geo::read_shape(geo::shape_file(dir / "data", report.name)), {});
    EXPECT_TRUE(bounds(obj).isApprox(bounds(normalised), 1e-5)) << bounds(obj) << "\nvs\n" << bounds(normalised);
  }

  // In the source frame the long box is where its OBJ put it, [0, 3] x [0, 1] x [0, 1].
  ExportOptions source = options;
  source.out = dir / "export-source";
  source.shapes = {"long"};
  source.frame = ExportFrame::source;
  ASSERT_EQ(export_run(source, {}).size(), 1u);
  Eigen::Matrix<double, 2, 3> box;
  box << 0, 0, 0, 3, 1, 1;
  EXPECT_LT((bounds(geo::load_mesh(source.out / "long/model.obj")) - box).cwiseAbs().maxCoeff(), 1e-5);

  // The tall box's source mesh is damaged: its report says why, the long box is written again,
  // the tall box's earlier export stays as it was.
  const std::string tall_before = test::read_file(options.out / "tall/model.obj");
  test::write_file(dir / "in/tall.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  calls.clear();
  const std::vector<ExportedShapeReport> again = export_run(options, callbacks);
  EXPECT_EQ(calls, (std::vector<std::string>{"long 1/2", "tall 2/2 failed"}));
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[0].failure, "");
  EXPECT_NE(again[1].failure.find("tall.obj"), std::string::npos) << again[1].failure;
  EXPECT_EQ(again[1].faces, 0);
  EXPECT_EQ(test::read_file(options.out / "tall/model.obj"), tall_before);
  EXPECT_EQ(files_in(options.out), (std::set<std::string>{"long", "tall"}));  // no temporary folder left
}

}  // namespace
}  // namespace auvnet::texture
