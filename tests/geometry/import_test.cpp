#include "auvnet/geometry/import.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "auvnet/geometry/error.h"
#include "test_meshes.h"

namespace geo = auvnet::geometry;
using auvnet::test::ScratchDir;
using auvnet::test::write_file;

namespace {

// An OBJ with two materials: a red texture on the first face, a blue colour on the second.
void write_two_material_obj(const ScratchDir& dir, bool with_texture_file) {
  write_file(dir / "model.mtl", "newmtl painted\nKd 1 1 1\nmap_Kd red.png\n\nnewmtl plain\nKd 0 0 1\nd 0.5\n");
  write_file(dir / "model.obj",
             "mtllib model.mtl\n"
             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
             "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
             "usemtl painted\nf 1/1 2/2 3/3\n"
             "usemtl plain\nf 1/5 3/5 4/5\n");
  if (with_texture_file) cv::imwrite((dir / "red.png").string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(0, 0, 255)));
}

int material_of_face_with_vertex(const geo::Mesh& mesh, const Eigen::RowVector3d& position) {
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.V.row(mesh.F(f, k)) == position) return mesh.FM[f];
    }
  }
  return -1;
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

}  // namespace

TEST(Import, ObjWithSeveralMaterials) {
  ScratchDir dir;
  write_two_material_obj(dir, true);
  std::vector<std::string> warnings;
  const geo::Mesh mesh = geo::load_mesh(dir / "model.obj", {{}, [&](const std::string& w) { warnings.push_back(w); }});
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(mesh.F.rows(), 2);
  EXPECT_EQ(mesh.V.rows(), 4);  // the shared corners are welded although their UVs differ
  ASSERT_TRUE(mesh.has_uvs());
  const int painted = material_of_face_with_vertex(mesh, {1, 0, 0});
  const int plain = material_of_face_with_vertex(mesh, {0, 1, 0});
  ASSERT_NE(painted, plain);
  EXPECT_EQ(mesh.materials[painted].name, "painted");
  ASSERT_FALSE(mesh.materials[painted].texture.empty());
  EXPECT_EQ(mesh.materials[painted].texture.at<cv::Vec4b>(0, 0), cv::Vec4b(255, 0, 0, 255));  // RGBA order
  EXPECT_TRUE(mesh.materials[plain].texture.empty());
  EXPECT_TRUE(mesh.materials[plain].diffuse.isApprox(Eigen::Vector4f(0, 0, 1, 0.5f)));
}

TEST(Import, MissingTextureWarnsAndKeepsTheColour) {
  ScratchDir dir;
  write_two_material_obj(dir, false);
  std::vector<std::string> warnings;
  const geo::Mesh mesh = geo::load_mesh(dir / "model.obj", {{}, [&](const std::string& w) { warnings.push_back(w); }});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("red.png"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("model.obj"), std::string::npos) << warnings[0];
  for (const auto& material : mesh.materials) EXPECT_TRUE(material.texture.empty());
}

TEST(Import, TextureGivenForAnObjThatNamesNone) {
  ScratchDir dir;
  write_file(dir / "plain.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n");
  cv::imwrite((dir / "green.png").string(), cv::Mat(2, 2, CV_8UC3, cv::Scalar(0, 255, 0)));
  const geo::Mesh mesh = geo::load_mesh(dir / "plain.obj", {dir / "green.png", {}});
  ASSERT_EQ(mesh.materials.size(), 1u);
  ASSERT_FALSE(mesh.materials[0].texture.empty());
  EXPECT_EQ(mesh.materials[0].texture.at<cv::Vec4b>(1, 1), cv::Vec4b(0, 255, 0, 255));
}

TEST(Import, SpotWithItsTexture) {
  const std::filesystem::path spot = std::filesystem::path(AUVNET_SAMPLE_DATA_DIR) / "spot";  // bundled
  const geo::Mesh mesh = geo::load_mesh(spot / "spot_triangulated.obj", {spot / "spot_texture.png", {}});
  EXPECT_EQ(mesh.F.rows(), 5856);
  EXPECT_TRUE(mesh.has_uvs());
  EXPECT_EQ(mesh.materials[0].texture.cols, 1024);
}

TEST(Import, PlyOffAndGltf) {
  ScratchDir dir;
  write_file(dir / "t.ply",
             "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  EXPECT_EQ(geo::load_mesh(dir / "t.ply").F.rows(), 2);  // the quad is triangulated
  write_file(dir / "t.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  EXPECT_EQ(geo::load_mesh(dir / "t.off").F.rows(), 2);

  // A one-triangle glTF with its buffer inline, and a base colour.
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t indices[4] = {0, 1, 2, 0};
  std::string buffer(reinterpret_cast<const char*>(positions), sizeof positions);
  buffer.append(reinterpret_cast<const char*>(indices), sizeof indices);
  write_file(dir / "t.gltf", R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
    "nodes":[{"mesh":0,"translation":[5,0,0]}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],
    "materials":[{"pbrMetallicRoughness":{"baseColorFactor":[1,0.5,0.25,1]}}],
    "buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,)" + base64(buffer) + R"("}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                 {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})");
  const geo::Mesh gltf = geo::load_mesh(dir / "t.gltf");
  ASSERT_EQ(gltf.F.rows(), 1);
  EXPECT_DOUBLE_EQ(gltf.V.col(0).minCoeff(), 5.0);  // the node's translation is applied
  EXPECT_TRUE(gltf.materials[gltf.FM[0]].diffuse.isApprox(Eigen::Vector4f(1, 0.5f, 0.25f, 1)));
}

TEST(Import, GivenNormalsDecideTheWinding) {
  // Wound clockwise seen from +z, with normals +z: the face is turned to agree with its normals.
  ScratchDir dir;
  write_file(dir / "cw.obj", "v 0 0 0\nv 0 1 0\nv 1 0 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1 3 2\n");
  const geo::Mesh mesh = geo::load_mesh(dir / "cw.obj");
  ASSERT_EQ(mesh.F.rows(), 2);
  for (Eigen::Index f = 0; f < 2; ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    EXPECT_GT((b - a).cross(c - a).z(), 0.0) << "face " << f;
  }
}

TEST(Import, BadInputsNameTheFileAndTheProblem) {
  ScratchDir dir;
  write_file(dir / "vertices_only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  // Binary, so the NaN reaches the importer as it is (text parsers differ on "nan").
  const float nan_vertices[9] = {0, 0, 0, std::nanf(""), 0, 0, 0, 1, 0};
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  ply.append(reinterpret_cast<const char*>(nan_vertices), sizeof nan_vertices);
  const unsigned char face[13] = {3, 0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0};
  ply.append(reinterpret_cast<const char*>(face), sizeof face);
  write_file(dir / "nan.ply", ply);
  write_file(dir / "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  write_file(dir / "corrupt.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nend_header\n\x01\x02");
  const std::pair<const char*, const char*> cases[] = {
      {"missing.obj", "no such file"}, {"vertices_only.obj", ""}, {"nan.ply", "NaN"},
      {"flat.obj", "zero area"},       {"corrupt.ply", ""}};
  for (const auto& [file, reason] : cases) {
    try {
      geo::load_mesh(dir / file);
      ADD_FAILURE() << file << " loaded";
    } catch (const geo::GeometryError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(file), std::string::npos) << message;
      EXPECT_NE(message.find(reason), std::string::npos) << message;
    }
  }
}
