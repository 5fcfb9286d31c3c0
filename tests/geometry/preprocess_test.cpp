#include "auvnet/geometry/preprocess_batch.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/dataset_preset.h"
#include "auvnet/geometry/error.h"
#include "test_meshes.h"

namespace geo = auvnet::geometry;
namespace fs = std::filesystem;
using auvnet::test::ScratchDir;

namespace {

geo::PreprocessSettings small_settings() {
  geo::PreprocessSettings settings;
  settings.points = 2000;
  settings.voxel_resolution = 16;
  settings.neighbour_radius = 0.05f;
  settings.neighbours_per_point = 4;
  return settings;
}


}  // namespace

TEST(ShapeSources, NamesShapesByFolderOrPath) {
  ScratchDir dir;
  auvnet::test::write_file(dir / "cars/350Z/model.obj", "");
  auvnet::test::write_file(dir / "cars/350Z/body.png", "");
  auvnet::test::write_file(dir / "cars/two/a.obj", "");
  auvnet::test::write_file(dir / "cars/two/b.ply", "");
  auvnet::test::write_file(dir / "cars/top.off", "");
  const auto shapes = geo::find_shapes(dir / "cars");
  std::vector<std::string> names;
  for (const auto& s : shapes) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"350Z", "top", "two-a", "two-b"}));

  auvnet::test::write_file(dir / "cars/list.txt", "# two cars\n350Z\n\ntwo/a.obj\n");
  const auto listed = geo::find_shapes(dir / "cars/list.txt");
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_EQ(listed[0].name, "350Z");
  EXPECT_EQ(listed[0].mesh.filename(), "model.obj");
  EXPECT_EQ(listed[1].name, "a");

  auvnet::test::write_file(dir / "bad.txt", "nothing-here\n");
  EXPECT_THROW(geo::find_shapes(dir / "bad.txt"), geo::GeometryError);
  EXPECT_THROW(geo::find_shapes(dir / "absent"), geo::GeometryError);
}

TEST(Shards, SplitTheCollection) {
  std::vector<geo::ShapeSource> shapes;
  for (int i = 0; i < 7; ++i) shapes.push_back({std::to_string(i), {}});
  const auto second = geo::select_shard(shapes, geo::parse_shard("1/3"));
  ASSERT_EQ(second.size(), 2u);
  EXPECT_EQ(second[0].name, "1");
  EXPECT_EQ(second[1].name, "4");
  for (const char* bad : {"3/3", "-1/2", "1", "a/b", "1/0", "1/2x"}) {
    EXPECT_THROW(geo::parse_shard(bad), geo::GeometryError) << bad;
  }
}

TEST(PreprocessBatch, BadFilesFailAloneAndGoodOnesAreKept) {
  ScratchDir dir;
  auvnet::test::write_plain_obj(dir / "in/good.obj", auvnet::test::box({0, 0, 0}, {2, 1, 1}));
  auvnet::test::write_plain_obj(dir / "in/also_good.obj", auvnet::test::box({0, 0, 0}, {1, 1, 3}));
  auvnet::test::write_file(dir / "in/empty.obj", "v 0 0 0\n");
  auvnet::test::write_file(dir / "in/nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  const auto shapes = geo::find_shapes(dir / "in");
  const fs::path out = dir / "out";
  const auto settings = small_settings();

  int reported = 0;
  auto results = geo::preprocess_batch(shapes, out, settings, 2, [&](const geo::ShapeResult&) { ++reported; });
  EXPECT_EQ(reported, 4);
  std::map<std::string, geo::ShapeResult> by_name;
  for (const auto& r : results) by_name[r.source.name] = r;
  EXPECT_EQ(by_name["good"].outcome, geo::Outcome::processed);
  EXPECT_EQ(by_name["also_good"].outcome, geo::Outcome::processed);
  EXPECT_EQ(by_name["empty"].outcome, geo::Outcome::failed);
  EXPECT_NE(by_name["empty"].error.find("empty.obj"), std::string::npos) << by_name["empty"].error;
  EXPECT_EQ(by_name["nan"].outcome, geo::Outcome::failed);
  EXPECT_NE(by_name["nan"].error.find("nan.obj"), std::string::npos);
  EXPECT_FALSE(fs::exists(geo::shape_file(out, "empty")));
  EXPECT_EQ(geo::read_manifest(out).size(), 2u);

  // Normalised into the unit cube, longest side 1.
  const geo::ShapeRecord good = geo::read_shape(geo::shape_file(out, "good"));
  EXPECT_LE(good.cloud.points.cwiseAbs().maxCoeff(), 0.5f + 1e-6f);
  EXPECT_NEAR(good.cloud.points.col(0).maxCoeff() - good.cloud.points.col(0).minCoeff(), 1.0f, 0.01f);
  EXPECT_EQ(good.cloud.size(), 2000);

  // A re-run keeps complete shapes untouched and only retries the failed ones.
  const std::string before = auvnet::test::read_file(geo::shape_file(out, "good"));
  results = geo::preprocess_batch(shapes, out, settings, 1, {});
  for (const auto& r : results) {
    if (r.source.name == "good") EXPECT_EQ(r.outcome, geo::Outcome::skipped);
  }
  EXPECT_EQ(auvnet::test::read_file(geo::shape_file(out, "good")), before);

  // Other settings redo the shape.
  auto denser = settings;
  denser.points = 3000;
  results = geo::preprocess_batch({{"good", dir / "in/good.obj"}}, out, denser, 1, {});
  EXPECT_EQ(results[0].outcome, geo::Outcome::processed);
  EXPECT_EQ(geo::read_shape(geo::shape_file(out, "good")).cloud.size(), 3000);
}

TEST(PreprocessBatch, SameSeedGivesByteIdenticalDatasets) {
  ScratchDir dir;
  // Three shapes, so that the run with 2 jobs really has two threads at work (one shape per job
  // at most: with a single shape both runs would be one thread).
  auvnet::test::write_plain_obj(dir / "in/box.obj", auvnet::test::box({0, 0, 0}, {2, 1, 1}));
  auvnet::test::write_plain_obj(dir / "in/long.obj", auvnet::test::box({0, 0, 0}, {3, 1, 1}));
  auvnet::test::write_plain_obj(dir / "in/tall.obj", auvnet::test::box({0, 0, 0}, {1, 1, 2}));
  const auto shapes = geo::find_shapes(dir / "in");
  ASSERT_EQ(shapes.size(), 3u);
  auto settings = small_settings();
  settings.seed = 5;
  geo::preprocess_batch(shapes, dir / "a", settings, 1, {});
  geo::preprocess_batch(shapes, dir / "b", settings, 2, {});
  settings.seed = 6;
  geo::preprocess_batch(shapes, dir / "c", settings, 1, {});
  for (const char* name : {"box", "long", "tall"}) {
    const std::string a = auvnet::test::read_file(geo::shape_file(dir / "a", name));
    EXPECT_EQ(a, auvnet::test::read_file(geo::shape_file(dir / "b", name))) << name;
    EXPECT_NE(a, auvnet::test::read_file(geo::shape_file(dir / "c", name))) << name;
  }
  EXPECT_EQ(auvnet::test::read_file(dir / "a/manifest.json"), auvnet::test::read_file(dir / "b/manifest.json"));
}

TEST(PreprocessBatch, RealCarsInTheShapenetCarFrame) {
  const fs::path data = auvnet::test::shared_data();
  if (data.empty()) GTEST_SKIP() << "shared data not found";
  ScratchDir dir;
  const geo::DatasetPreset preset = geo::load_dataset_preset("vdrift-cars");
  auto settings = small_settings();
  settings.points = 20000;
  settings.source = *preset.source;
  settings.target = preset.target;
  settings.prior = preset.prior;
  // Both are wound clockwise in the file, with outward normals given: the normals must win.
  const std::vector<geo::ShapeSource> shapes = {{"350Z", data / "cars-vdrift/350Z/model.obj"},
                                                {"CT", data / "cars-vdrift/CT/model.obj"}};
  const auto results = geo::preprocess_batch(shapes, dir.path(), settings, 2, {});
  for (const auto& r : results) {
    ASSERT_EQ(r.outcome, geo::Outcome::processed) << r.error;
    const geo::ShapeRecord car = geo::read_shape(geo::shape_file(dir.path(), r.source.name));
    const Eigen::Vector3f lo = car.cloud.points.colwise().minCoeff(), hi = car.cloud.points.colwise().maxCoeff();
    const Eigen::Vector3f extent = hi - lo;
    // A car is longest front to back (+x here), wider than tall.
    EXPECT_NEAR(extent.x(), 1.0f, 0.01f) << r.source.name;
    EXPECT_GT(extent.z(), extent.y()) << r.source.name;
    EXPECT_LE(car.cloud.points.cwiseAbs().maxCoeff(), 0.5f + 1e-5f);
    EXPECT_GE(car.cloud.colors.minCoeff(), 0.0f);
    EXPECT_LE(car.cloud.colors.maxCoeff(), 1.0f);
    EXPECT_EQ(car.material_count, 2);  // body and glass; the importer's unused default is dropped
    EXPECT_EQ(car.prior_targets.masks.rows(), 20000);
    // Roofs face up: the points in the top tenth have normals pointing mostly up.
    float up = 0;
    int top = 0;
    for (Eigen::Index i = 0; i < car.cloud.size(); ++i) {
      if (car.cloud.points(i, 1) > hi.y() - 0.1f * extent.y()) up += car.cloud.normals(i, 1), ++top;
    }
    EXPECT_GT(up / top, 0.5f) << r.source.name;
  }
}

TEST(PreprocessSettings, ReadBackWhatTheyWrite) {
  namespace geometry = auvnet::geometry;
  geometry::PreprocessSettings s;
  s.source = geometry::make_frame("+z", "+y");
  s.points = 1234;
  s.voxel_resolution = 32;
  s.neighbour_radius = 0.03f;
  s.neighbours_per_point = 7;
  s.seed = 42;
  s.prior = "shapenet-cars";
  s.texture = "skin.png";
  s.simplify_faces = 5000;
  const geometry::PreprocessSettings back = geometry::PreprocessSettings::from_json(s.to_json());
  EXPECT_EQ(back.to_json(), s.to_json());
  EXPECT_THROW(geometry::PreprocessSettings::from_json("{\"points\": 3}"), geometry::GeometryError);
}
