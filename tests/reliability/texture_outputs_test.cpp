// What the tools write, whatever the input: glTF normals of unit length, refusals of image sizes
// that cannot be made, errors of worker threads that reach the caller.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "auvnet/common/threads.h"
#include "auvnet/geometry/export.h"
#include "auvnet/texture/chart_texture.h"
#include "auvnet/texture/error.h"
#include "auvnet/texture/render.h"
#include "test_meshes.h"

namespace geo = auvnet::geometry;
namespace texture = auvnet::texture;

namespace {

// The NORMAL values of every primitive of a GLB that write_glb wrote.
std::vector<Eigen::Vector3f> glb_normals(const std::string& glb) {
  uint32_t json_length = 0;
  std::memcpy(&json_length, glb.data() + 12, 4);
  const nlohmann::json gltf = nlohmann::json::parse(glb.substr(20, json_length));
  const char* bin = glb.data() + 20 + json_length + 8;
  std::vector<Eigen::Vector3f> normals;
  for (const auto& primitive : gltf["meshes"][0]["primitives"]) {
    const auto& accessor = gltf["accessors"][primitive["attributes"]["NORMAL"].get<size_t>()];
    const auto& view = gltf["bufferViews"][accessor["bufferView"].get<size_t>()];
    const size_t offset = view["byteOffset"].get<size_t>();
    for (size_t i = 0; i < accessor["count"].get<size_t>(); ++i) {
      float n[3];
      std::memcpy(n, bin + offset + 12 * i, 12);
      normals.emplace_back(n[0], n[1], n[2]);
    }
  }
  return normals;
}

}  // namespace

TEST(GlbNormals, ZeroAndDegenerateNormalsAreWrittenAsUnitVectors) {
  auvnet::test::ScratchDir dir;
  geo::Mesh mesh = auvnet::test::checker_quad(2, 4);
  // A third face without area (its corners on one line) and every normal of zero length, as
  // meshes with degenerate faces come out of some exporters.
  mesh.V.conservativeResize(mesh.V.rows() + 1, 3);
  mesh.V.row(mesh.V.rows() - 1) = 0.5 * (mesh.V.row(0) + mesh.V.row(1));
  mesh.F.conservativeResize(mesh.F.rows() + 1, 3);
  mesh.F.row(mesh.F.rows() - 1) << 0, static_cast<int>(mesh.V.rows()) - 1, 1;
  mesh.FUV.conservativeResize(mesh.F.rows(), 3);
  mesh.FUV.row(mesh.F.rows() - 1) << 0, 0, 0;
  mesh.FM.conservativeResize(mesh.F.rows());
  mesh.FM[mesh.F.rows() - 1] = 0;
  mesh.N = Eigen::MatrixXd::Zero(1, 3);
  mesh.FN = Eigen::MatrixXi::Zero(mesh.F.rows(), 3);
  geo::write_glb(dir / "m.glb", mesh);
  const std::vector<Eigen::Vector3f> normals = glb_normals(auvnet::test::read_file(dir / "m.glb"));
  ASSERT_FALSE(normals.empty());
  for (const Eigen::Vector3f& n : normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-6f) << n.transpose();
}

TEST(TextureSize, SizesThatCannotBeMadeAreRefusedBeforeAnyWork) {
  texture::TextureOptions options;
  for (int size : {0, -1, texture::kMaxTextureSize + 1, 65536}) {
    options.size = size;
    EXPECT_THROW(texture::check_texture_options(options), texture::TextureError) << size;
  }
  options.size = 64;
  EXPECT_NO_THROW(texture::check_texture_options(options));
}

TEST(RenderPreview, AnEmptyImageIsRefused) {
  const geo::Mesh mesh = auvnet::test::checker_quad(2, 4);
  EXPECT_THROW(texture::render_preview(mesh, {1, 1, 1}, {0, 1, 0}, 0, 0), texture::TextureError);
  EXPECT_EQ(texture::render_preview(mesh, {1, 1, 1}, {0, 1, 0}, 8, 6).cols, 8);
}

TEST(Threads, AWorkersExceptionReachesTheCaller) {
  std::vector<int> done(4, 0);
  EXPECT_THROW(auvnet::run_on_threads(4,
                                      [&](int i) {
                                        if (i == 2) throw std::runtime_error("chart 2 failed");
                                        done[static_cast<size_t>(i)] = 1;
                                      }),
               std::runtime_error);
  EXPECT_EQ(done, (std::vector<int>{1, 1, 0, 1}));  // the others still ran to their end
}
