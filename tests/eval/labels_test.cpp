#include <gtest/gtest.h>

#include <fstream>

#include "auvnet/eval/error.h"
#include "auvnet/eval/label_images.h"
#include "auvnet/eval/part_labels.h"
#include "auvnet/geometry/shape_mesh.h"
#include "test_meshes.h"

namespace auvnet::eval {
namespace {

void write(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text; }

TEST(PartLabels, ReadsFaceAndPointFormsAndNamesTheFileOnErrors) {
  test::ScratchDir dir;
  write(dir.path() / "faces.json", R"({"part_names": ["a", "b"], "face_labels": [0, 1, -1], "extra": 3})");
  const PartLabels faces = read_part_labels(dir.path() / "faces.json");
  EXPECT_EQ(faces.part_names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(faces.face_labels, (Eigen::VectorXi(3) << 0, 1, -1).finished());
  write(dir.path() / "points.json", R"({"part_names": ["a"], "point_labels": [0, 0]})");
  EXPECT_EQ(read_part_labels(dir.path() / "points.json").point_labels.size(), 2);

  write(dir.path() / "bad.json", R"({"part_names": ["a", "b"], "face_labels": [0, 2]})");
  try {
    read_part_labels(dir.path() / "bad.json");
    FAIL() << "a label out of range was accepted";
  } catch (const EvalError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("face_labels[1]"), std::string::npos);
  }
  write(dir.path() / "none.json", R"({"part_names": ["a"]})");
  EXPECT_THROW(read_part_labels(dir.path() / "none.json"), EvalError);
  EXPECT_THROW(read_part_labels(dir.path() / "missing.json"), EvalError);
}

TEST(PartLabels, MatchesReorderedFacesByTheirCentroids) {
  test::ScratchDir dir;
  // Two triangles and a quad's worth of OBJ faces (with texture and normal indices, one negative).
  write(dir.path() / "m.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nv 6 5 5\nv 5 6 5\nvt 0 0\n"
        "f 1/1 2/1 3/1\nf 4//1 5//1 -1//1\n");
  const Eigen::MatrixXd centroids = obj_face_centroids(dir.path() / "m.obj");
  ASSERT_EQ(centroids.rows(), 2);
  EXPECT_TRUE(centroids.row(1).isApprox(Eigen::RowVector3d(16.0 / 3, 16.0 / 3, 5)));
  // The loaded mesh has its faces the other way round, plus a face that is nowhere in the file.
  geometry::Mesh mesh;
  mesh.V.resize(9, 3);
  mesh.V << 5, 5, 5, 6, 5, 5, 5, 6, 5, 0, 0, 0, 1, 0, 0, 0, 1, 0, 9, 9, 9, 9, 8, 9, 8, 9, 9;
  mesh.F.resize(3, 3);
  mesh.F << 0, 1, 2, 3, 4, 5, 6, 7, 8;
  const FaceLabelMatch match = match_face_labels(centroids, (Eigen::VectorXi(2) << 7, 3).finished(), mesh, 1e-6);
  EXPECT_EQ(match.labels, (Eigen::VectorXi(3) << 3, 7, -1).finished());
  EXPECT_EQ(match.matched, 2);
  EXPECT_DOUBLE_EQ(match.rate(), 2.0 / 3.0);
  write(dir.path() / "bad.obj", "v 0 0 0\nf 1 2 3\n");
  EXPECT_THROW(obj_face_centroids(dir.path() / "bad.obj"), EvalError);
}

TEST(PartLabels, EveryFaceOfARealCarFindsItsLabelThoughTheImporterReordersThem) {
  const std::filesystem::path car = std::filesystem::path(AUVNET_SHARED_DATA_DIR) / "cars-vdrift" / "350Z";
  if (!std::filesystem::exists(car / "parts.json")) GTEST_SKIP() << "no shared data at " << car;
  const PartLabels labels = read_part_labels(car / "parts.json");
  const Eigen::MatrixXd centroids = obj_face_centroids(car / "model.obj");
  ASSERT_EQ(centroids.rows(), labels.face_labels.size());
  const geometry::Mesh mesh = geometry::load_source_mesh(car / "model.obj", {}, [](const std::string&) {});
  const FaceLabelMatch match = match_face_labels(centroids, labels.face_labels, mesh, 1e-5);
  EXPECT_EQ(match.matched, mesh.F.rows());
  // How many the index alone would label right: Assimp may reorder faces across material splits
  // (printed, not asserted: for this file the order happens to survive).
  long same = 0;
  for (Eigen::Index f = 0; f < std::min(mesh.F.rows(), labels.face_labels.size()); ++f) same += match.labels[f] == labels.face_labels[f];
  std::printf("350Z: %ld faces loaded, %ld matched; %ld of them would get the right label by index\n",
              static_cast<long>(mesh.F.rows()), match.matched, same);
}

TEST(LabelImages, RasterisedFacesCarryTheirLabelsAndEmptyTexelsTheNearest) {
  // The square's two triangles in chart 0: the lower-right one (below the diagonal) label 1,
  // the upper-left one label 2; a third face, in chart 1, covers only the lower-left quarter.
  Eigen::MatrixXd V(7, 3), UV(7, 2);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 0.5, 0, 1, 0, 0.5, 1;
  UV << 0, 0, 1, 0, 1, 1, 0, 1, 0, 0, 0.5, 0, 0, 0.5;
  Eigen::MatrixXi F(3, 3);
  F << 0, 1, 2, 0, 2, 3, 4, 5, 6;
  const Eigen::VectorXi chart = (Eigen::VectorXi(3) << 0, 0, 1).finished();
  const Eigen::VectorXi labels = (Eigen::VectorXi(3) << 1, 2, 0).finished();
  const LabelImages images = rasterise_labels(V, F, UV, F, chart, labels, 3, 16);
  ASSERT_EQ(images.images.size(), 3u);
  EXPECT_EQ(images.at(0, {0.9, 0.1}), 1);
  EXPECT_EQ(images.at(0, {0.1, 0.9}), 2);
  EXPECT_EQ(images.at(1, {0.1, 0.1}), 0);
  EXPECT_EQ(images.at(1, {0.95, 0.95}), 0);  // uncovered: the nearest covered texel's label
  EXPECT_EQ(images.at(2, {0.5, 0.5}), -1);   // a chart with no faces
  EXPECT_EQ(images.at(0, {2.0, -1.0}), 1);   // clamped to the lower-right corner
}

}  // namespace
}  // namespace auvnet::eval
