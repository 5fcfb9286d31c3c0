// Bad input where it enters the geometry layer: OBJ text that Assimp lets through, shape files
// with NaN or wrong indices, settings that would be silently wrong, and what a killed run leaves.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <thread>

#include "message_of.h"
#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/export.h"
#include "auvnet/geometry/import.h"
#include "auvnet/geometry/preprocess_batch.h"
#include "test_meshes.h"

namespace geo = auvnet::geometry;
namespace fs = std::filesystem;
using auvnet::test::ScratchDir;
using auvnet::test::write_file;

using auvnet::test::message_of;

namespace {

constexpr const char* kSquare =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "f 1/1 2/2 3/3\nf 1/1 3/3 4/4";

// A process id that no running process has: a child's, once it has exited and been reaped.
long dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

geo::PreprocessSettings small_settings() {
  geo::PreprocessSettings settings;
  settings.points = 2000;
  settings.voxel_resolution = 16;
  return settings;
}

}  // namespace

TEST(ObjText, ACompleteFileWithoutItsLastNewlineIsRead) {
  ScratchDir dir;
  write_file(dir / "square.obj", kSquare);
  EXPECT_EQ(geo::load_mesh(dir / "square.obj").F.rows(), 2);
}

TEST(ObjText, AFileCutInsideItsLastFaceIsRefused) {
  ScratchDir dir;
  const std::string whole = kSquare;
  // Cut after "4/" (an index gone) and after "3/3 " (a corner gone): Assimp reads both.
  for (size_t keep : {whole.size() - 1, whole.size() - 4}) {
    write_file(dir / "cut.obj", whole.substr(0, keep));
    const std::string message = message_of<geo::GeometryError>([&] { geo::load_mesh(dir / "cut.obj"); });
    EXPECT_NE(message.find("ends inside a face"), std::string::npos) << "cut at " << keep << ": '" << message << "'";
    EXPECT_NE(message.find("cut.obj"), std::string::npos);
  }
}

TEST(ObjText, NanAndInfiniteCoordinatesAreRefusedWithTheirLine) {
  ScratchDir dir;
  for (const std::string bad : {"vt nan nan", "v inf 0 0", "vn 0 -nan 1"}) {
    write_file(dir / "bad.obj", std::string(kSquare) + "\n" + bad + "\n");
    const std::string message = message_of<geo::GeometryError>([&] { geo::load_mesh(dir / "bad.obj"); });
    EXPECT_NE(message.find("line 11"), std::string::npos) << bad << ": '" << message << "'";
  }
}

TEST(ObjText, AMissingMaterialLibraryIsWarnedAbout) {
  ScratchDir dir;
  write_file(dir / "square.obj", std::string("mtllib gone.mtl\n") + kSquare + "\n");
  std::vector<std::string> warnings;
  geo::ImportOptions options;
  options.warn = [&](const std::string& w) { warnings.push_back(w); };
  geo::load_mesh(dir / "square.obj", options);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("'gone.mtl' not found"), std::string::npos) << warnings[0];

  write_file(dir / "gone.mtl", "newmtl m\nKd 1 0 0\n");
  warnings.clear();
  geo::load_mesh(dir / "square.obj", options);
  EXPECT_TRUE(warnings.empty());
}

TEST(PlyHeader, CountsThatTheFileCannotHoldAreRefusedAtOnce) {
  ScratchDir dir;
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face FACES\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  std::string good = header, hostile = header;
  good.replace(good.find("FACES"), 5, "1");
  hostile.replace(hostile.find("FACES"), 5, "100000000");
  write_file(dir / "good.ply", good);
  EXPECT_EQ(geo::load_mesh(dir / "good.ply").F.rows(), 1);
  write_file(dir / "hostile.ply", hostile);
  const std::string message = message_of<geo::GeometryError>([&] { geo::load_mesh(dir / "hostile.ply"); });  // Assimp alone: minutes
  EXPECT_NE(message.find("declares 100000000 face elements"), std::string::npos) << message;
}

TEST(MeshCheck, NanTextureCoordinatesAndNormalsAreNeverWritten) {
  ScratchDir dir;
  geo::Mesh mesh = auvnet::test::checker_quad(2, 4);
  mesh.UV(0, 1) = std::nan("");
  EXPECT_NE(message_of<geo::GeometryError>([&] { geo::write_obj(dir / "a.obj", mesh); }).find("texture coordinates are NaN"), std::string::npos);
  EXPECT_NE(message_of<geo::GeometryError>([&] { geo::write_glb(dir / "a.glb", mesh); }).find("texture coordinates are NaN"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "a.obj"));
  EXPECT_FALSE(fs::exists(dir / "a.glb"));
}

TEST(ShapeFile, NanValuesAndIndicesOutsideTheCloudAreRefusedOnRead) {
  ScratchDir dir;
  auvnet::test::write_plain_obj(dir / "in/box.obj", auvnet::test::box({0, 0, 0}, {2, 1, 1}));
  geo::preprocess_batch(geo::find_shapes(dir / "in"), dir / "data", small_settings(), 1, {});
  const fs::path file = geo::shape_file(dir / "data", "box");
  const geo::ShapeRecord good = geo::read_shape(file);

  geo::ShapeRecord nan_points = good;
  nan_points.cloud.points(7, 1) = std::nanf("");
  geo::write_shape(dir / "nan.hdf5", nan_points);
  EXPECT_NE(message_of<geo::GeometryError>([&] { geo::read_shape(dir / "nan.hdf5"); }).find("'vertices' holds NaN"), std::string::npos);

  geo::ShapeRecord inf_voxels = good;
  inf_voxels.voxels.values[3] = INFINITY;
  geo::write_shape(dir / "inf.hdf5", inf_voxels);
  EXPECT_NE(message_of<geo::GeometryError>([&] { geo::read_shape(dir / "inf.hdf5"); }).find("'voxel_color' holds NaN"), std::string::npos);

  geo::ShapeRecord far = good;
  far.neighbours.indices(0, 0) = static_cast<int>(good.cloud.size()) + 5;
  geo::write_shape(dir / "far.hdf5", far);
  EXPECT_NE(message_of<geo::GeometryError>([&] { geo::read_shape(dir / "far.hdf5"); }).find("'neighbours' holds point indices"),
            std::string::npos);
}

TEST(PreprocessBatch, ASkippedShapeIsOneThatReadsBackWhole) {
  ScratchDir dir;
  auvnet::test::write_plain_obj(dir / "in/box.obj", auvnet::test::box({0, 0, 0}, {2, 1, 1}));
  const auto shapes = geo::find_shapes(dir / "in");
  geo::preprocess_batch(shapes, dir / "data", small_settings(), 1, {});
  EXPECT_EQ(geo::preprocess_batch(shapes, dir / "data", small_settings(), 1, {})[0].outcome, geo::Outcome::skipped);

  // The same settings attribute, but a file that can no longer be trained on: made again.
  const fs::path file = geo::shape_file(dir / "data", "box");
  geo::ShapeRecord damaged = geo::read_shape(file);
  damaged.cloud.normals(0, 0) = std::nanf("");
  geo::write_shape(file, damaged);
  ASSERT_EQ(geo::read_shape_settings(file), small_settings().to_json());
  EXPECT_EQ(geo::preprocess_batch(shapes, dir / "data", small_settings(), 1, {})[0].outcome, geo::Outcome::processed);
  EXPECT_NO_THROW(geo::read_shape(file));
}

TEST(PreprocessBatch, TemporaryFilesOfAKilledRunAreRemovedAndLiveOnesKept) {
  ScratchDir dir;
  auvnet::test::write_plain_obj(dir / "in/box.obj", auvnet::test::box({0, 0, 0}, {2, 1, 1}));
  const std::string dead = ".vertices_normals_colors_voxels.hdf5.tmp" + std::to_string(dead_pid()) + "-0";
  const std::string live = ".vertices_normals_colors_voxels.hdf5.tmp" + std::to_string(::getppid()) + "-3";
  write_file(dir / "data/shapes/box" / dead, "half a file");
  write_file(dir / "data/shapes/box" / live, "another shard's file, being written");
  write_file(dir / "data" / (".manifest.json.tmp" + std::to_string(dead_pid()) + "-1"), "{");
  geo::preprocess_batch(geo::find_shapes(dir / "in"), dir / "data", small_settings(), 1, {});
  EXPECT_FALSE(fs::exists(dir / "data/shapes/box" / dead));
  EXPECT_TRUE(fs::exists(dir / "data/shapes/box" / live));
  size_t left = 0;
  for (const auto& entry : fs::directory_iterator(dir / "data")) left += entry.path().filename().string()[0] == '.';
  EXPECT_EQ(left, 0u);
}

TEST(PreprocessBatch, SettingsThatWouldBeSilentlyWrongAreRefused) {
  ScratchDir dir;
  auvnet::test::write_plain_obj(dir / "in/box.obj", auvnet::test::box({0, 0, 0}, {2, 1, 1}));
  const auto shapes = geo::find_shapes(dir / "in");
  for (int jobs : {0, -3}) {
    EXPECT_NE(message_of<geo::GeometryError>([&] { geo::preprocess_batch(shapes, dir / "data", small_settings(), jobs, {}); })
                  .find("job count"),
              std::string::npos);
  }
  geo::PreprocessSettings none = small_settings();
  none.neighbours_per_point = 0;  // the smoothness loss would be 0 whatever the map
  EXPECT_NE(message_of<geo::GeometryError>([&] { geo::preprocess_batch(shapes, dir / "data", none, 1, {}); }).find("neighbours per point"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(geo::shape_file(dir / "data", "box")));
}

TEST(AtomicFolder, AFinishedFolderReplacesTheOldOneWholeAndAFailedOneLeavesItAsItWas) {
  ScratchDir dir;
  auto write_folder = [&](const std::string& text, bool fail) {
    geo::write_atomically(dir / "shape", [&](const fs::path& partial) {
      fs::create_directories(partial);
      write_file(partial / "a.txt", text);
      if (fail) throw geo::GeometryError("stopped half way");
      write_file(partial / "b.txt", text);
    });
  };
  write_folder("old", false);
  EXPECT_THROW(write_folder("new", true), geo::GeometryError);
  EXPECT_EQ(auvnet::test::read_file(dir / "shape/a.txt"), "old");
  EXPECT_EQ(auvnet::test::read_file(dir / "shape/b.txt"), "old");
  write_folder("new", false);
  EXPECT_EQ(auvnet::test::read_file(dir / "shape/a.txt"), "new");
  size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1u);  // no temporary folder left beside it
}

TEST(AtomicFolder, TheFolderNeverGoesMissingWhileAFinishedOneReplacesIt) {
  // A process killed between "old folder aside" and "new folder in" would lose the shape (and the
  // next run removes the aside copy as a dead writer's): a reader must find one at every moment.
  ScratchDir dir;
  const fs::path shape = dir / "shape";
  auto write_folder = [&](int i) {
    geo::write_atomically(shape, [&](const fs::path& partial) {
      fs::create_directories(partial);
      write_file(partial / "a.txt", std::to_string(i));
    });
  };
  write_folder(0);
  std::atomic<bool> done{false};
  std::atomic<long> looks{0}, missing{0};
  std::thread reader([&] {
    while (!done) {
      missing += ::access((shape / "a.txt").c_str(), F_OK) != 0;
      ++looks;
    }
  });
  for (int i = 1; i <= 300; ++i) write_folder(i);
  done = true;
  reader.join();
  EXPECT_EQ(missing, 0) << "of " << looks << " looks";
  EXPECT_EQ(auvnet::test::read_file(shape / "a.txt"), "300");
}

TEST(AtomicFolder, AWritersErrorNamesTheTargetNotItsTemporaryName) {
  ScratchDir dir;
  const std::string message = message_of<geo::GeometryError>([&] {
    geo::write_atomically(dir / "shape", [&](const fs::path& partial) {
      throw geo::GeometryError((partial / "model.obj").string() + ": cannot write (disk full or no permission?)");
    });
  });
  EXPECT_EQ(message, (dir / "shape/model.obj").string() + ": cannot write (disk full or no permission?)");
}

TEST(AtomicFolder, AFailedWriteRemovesTheFoldersMadeForItButNoOthers) {
  // A full disk while auv-preprocess writes shapes/NAME/...hdf5 left an empty shapes/NAME behind.
  ScratchDir dir;
  write_file(dir / "shapes/kept/other.txt", "x");
  const auto fail = [](const fs::path&) { throw geo::GeometryError("disk full"); };
  EXPECT_THROW(geo::write_atomically(dir / "shapes/new/deeper/file.hdf5", fail), geo::GeometryError);
  EXPECT_THROW(geo::write_atomically(dir / "shapes/kept/file.hdf5", fail), geo::GeometryError);
  EXPECT_FALSE(fs::exists(dir / "shapes/new"));
  EXPECT_TRUE(fs::exists(dir / "shapes/kept/other.txt"));
}

TEST(AtomicFolder, TemporaryNamesAreRecognisedExactly) {
  long pid = 0;
  EXPECT_TRUE(geo::is_temporary_name(".model.obj.tmp1234-7", &pid));
  EXPECT_EQ(pid, 1234);
  EXPECT_TRUE(geo::is_temporary_name(".M8.tmp99-0", &pid));
  EXPECT_FALSE(geo::is_temporary_name("model.obj.tmp1234-7", &pid));
  EXPECT_FALSE(geo::is_temporary_name(".model.obj.tmp-7", &pid));
  EXPECT_FALSE(geo::is_temporary_name(".model.obj.tmp12x-7", &pid));
  EXPECT_FALSE(geo::is_temporary_name(".checkpoint.pt.tmp", &pid));
}
