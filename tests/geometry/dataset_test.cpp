#include "auvnet/geometry/dataset.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <thread>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/neighbours.h"
#include "auvnet/geometry/sample.h"
#include "test_meshes.h"

namespace geo = auvnet::geometry;
namespace fs = std::filesystem;
using auvnet::test::ScratchDir;

namespace {

geo::ShapeRecord small_record() {
  geo::ShapeRecord r;
  r.name = "quad";
  r.source = "/somewhere/quad.obj";
  r.material_count = 1;
  r.transform(0, 3) = 0.25;
  r.transform(1, 0) = 2.0;
  r.cloud = geo::sample_surface(auvnet::test::checker_quad(2, 2), 500, 1);
  r.voxels = geo::voxelize(r.cloud, 8);
  r.neighbours = geo::find_neighbours(r.cloud.points, 0.1f, 4, 2);
  r.prior = "some-prior";
  r.prior_targets.masks = geo::MaskMatrix::Zero(500, 2);
  r.prior_targets.masks.col(0).setOnes();
  r.prior_targets.uv = r.cloud.points.leftCols(2);
  r.settings = R"({"points":500})";
  return r;
}


}  // namespace

TEST(Dataset, RoundTrip) {
  ScratchDir dir;
  const geo::ShapeRecord r = small_record();
  const fs::path file = geo::shape_file(dir.path(), r.name);
  geo::write_shape(file, r);
  const geo::ShapeRecord back = geo::read_shape(file);
  EXPECT_EQ(back.name, r.name);
  EXPECT_EQ(back.source, r.source);
  EXPECT_EQ(back.material_count, 1);
  EXPECT_EQ(back.transform, r.transform);
  EXPECT_EQ(back.cloud.points, r.cloud.points);
  EXPECT_EQ(back.cloud.normals, r.cloud.normals);
  EXPECT_EQ(back.cloud.colors, r.cloud.colors);
  EXPECT_EQ(back.cloud.face, r.cloud.face);
  EXPECT_EQ(back.voxels.resolution, 8);
  EXPECT_EQ(back.voxels.values, r.voxels.values);
  EXPECT_EQ(back.neighbours.indices, r.neighbours.indices);
  EXPECT_EQ(back.neighbours.counts, r.neighbours.counts);
  EXPECT_EQ(back.prior, r.prior);
  EXPECT_EQ(back.prior_targets.masks, r.prior_targets.masks);
  EXPECT_EQ(back.prior_targets.uv, r.prior_targets.uv);
  EXPECT_EQ(geo::read_shape_settings(file), r.settings);
}

TEST(Dataset, SameRecordGivesByteIdenticalFiles) {
  ScratchDir dir;
  const geo::ShapeRecord r = small_record();
  geo::write_shape(dir / "a.hdf5", r);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a stored time stamp would differ
  geo::write_shape(dir / "b.hdf5", r);
  EXPECT_EQ(auvnet::test::read_file(dir / "a.hdf5"), auvnet::test::read_file(dir / "b.hdf5"));
}

TEST(Dataset, FailedWriteLeavesTheOldFileAndNoTemporary) {
  ScratchDir dir;
  const fs::path target = dir / "keep.txt";
  geo::write_text_atomically(target, "old");
  EXPECT_THROW(geo::write_atomically(target, [](const fs::path& temporary) {
                 std::ofstream(temporary) << "half";
                 throw geo::GeometryError("disk full");
               }),
               geo::GeometryError);
  EXPECT_EQ(auvnet::test::read_file(target), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(Dataset, ManifestListsCompleteShapes) {
  ScratchDir dir;
  geo::ShapeRecord r = small_record();
  geo::write_shape(geo::shape_file(dir.path(), "b"), (r.name = "b", r));
  geo::write_shape(geo::shape_file(dir.path(), "a"), (r.name = "a", r));
  geo::write_manifest(dir.path(), r.settings);
  const auto entries = geo::read_manifest(dir.path());
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].name, "a");
  EXPECT_EQ(entries[1].file, fs::path("shapes/b/vertices_normals_colors_voxels.hdf5"));
  EXPECT_EQ(entries[1].points, 500);
}

TEST(Dataset, UnreadableFilesAreClearErrors) {
  ScratchDir dir;
  auvnet::test::write_file(dir / "junk.hdf5", "not hdf5");
  try {
    geo::read_shape(dir / "junk.hdf5");
    FAIL();
  } catch (const geo::GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("junk.hdf5"), std::string::npos);
  }
  EXPECT_THROW(geo::read_shape(dir / "absent.hdf5"), geo::GeometryError);
  EXPECT_THROW(geo::read_manifest(dir.path()), geo::GeometryError);
}
