#include "auvnet/geometry/export.h"

#include <gtest/gtest.h>

#include "auvnet/geometry/import.h"
#include "test_meshes.h"

namespace auvnet::geometry {
namespace {

// The checker quad with a second, translucent material on the lower face.
Mesh two_material_quad() {
  Mesh mesh = test::checker_quad(2, 4);
  Material glass;
  glass.name = "glass";
  glass.texture = cv::Mat(4, 4, CV_8UC4, cv::Scalar(20, 40, 200, 100));
  glass.texture_path = "glass.png";
  mesh.materials.push_back(glass);
  mesh.FM[1] = 1;
  return mesh;
}

void expect_same_surface(const Mesh& written, const Mesh& read) {
  ASSERT_EQ(read.F.rows(), written.F.rows());
  ASSERT_TRUE(read.has_uvs());
  ASSERT_EQ(read.materials.size(), written.materials.size());
  for (Eigen::Index f = 0; f < written.F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      // Importers may reorder faces by material, so match each corner by position.
      bool found = false;
      for (Eigen::Index g = 0; g < read.F.rows() && !found; ++g) {
        for (int d = 0; d < 3 && !found; ++d) {
          if (!read.V.row(read.F(g, d)).isApprox(written.V.row(written.F(f, c)), 1e-6)) continue;
          if (read.FM[g] != written.FM[f]) continue;
          found = read.UV.row(read.FUV(g, d)).isApprox(written.UV.row(written.FUV(f, c)), 1e-6);
        }
      }
      EXPECT_TRUE(found) << "corner " << c << " of face " << f;
    }
  }
  for (size_t k = 0; k < written.materials.size(); ++k) {
    cv::Mat difference;
    cv::absdiff(read.materials[k].texture, written.materials[k].texture, difference);
    EXPECT_EQ(cv::countNonZero(difference.reshape(1)), 0) << "texture of material " << k;
  }
}

TEST(ExportObj, ReadsBackWithItsMaterialsAndTextures) {
  test::ScratchDir dir;
  const Mesh mesh = two_material_quad();
  write_obj(dir / "quad.obj", mesh);
  EXPECT_TRUE(std::filesystem::exists(dir / "quad.mtl"));
  EXPECT_TRUE(std::filesystem::exists(dir / "glass.png"));
  expect_same_surface(mesh, load_mesh(dir / "quad.obj"));
}

TEST(ExportGlb, ReadsBackWithAssimp) {
  test::ScratchDir dir;
  const Mesh mesh = two_material_quad();
  write_glb(dir / "quad.glb", mesh);
  const Mesh read = load_mesh(dir / "quad.glb");
  expect_same_surface(mesh, read);
}

TEST(ExportObj, AnUnwritableFolderIsAnErrorNamingTheFile) {
  test::ScratchDir dir;
  test::write_file(dir / "blocker", "a file, not a folder");
  try {
    write_obj(dir / "blocker" / "quad.obj", two_material_quad());
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("quad"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace auvnet::geometry
