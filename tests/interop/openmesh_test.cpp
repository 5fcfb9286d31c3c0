// auvnet Mesh <-> OpenMesh (interop/openmesh.h): halfedge texture coordinates, face texture
// indices as materials, face order, and the non-manifold faces OpenMesh refuses.
#include "auvnet/geometry/interop/openmesh.h"

#include <gtest/gtest.h>

#include "auvnet/geometry/error.h"
#include "round_trip_meshes.h"

namespace geometry = auvnet::geometry;
namespace interop = auvnet::geometry::interop;

namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  using TexCoord2D = OpenMesh::Vec2d;
};
using DoubleMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;
using FloatMesh = OpenMesh::TriMesh_ArrayKernelT<>;

TEST(OpenMeshInterop, SeamedCubeRoundTripsExactlyInDoubles) {
  const geometry::Mesh cube = auvnet::test::seamed_cube();
  const DoubleMesh om = interop::to_openmesh<DoubleMesh>(cube);
  ASSERT_EQ(om.n_vertices(), 8u);  // manifold: no vertex copied
  ASSERT_EQ(om.n_faces(), 12u);
  ASSERT_TRUE(om.has_halfedge_texcoords2D());
  ASSERT_TRUE(om.has_face_texture_index());
  for (const auto h : om.halfedges()) EXPECT_FALSE(om.is_boundary(h)) << "the cube is closed";
  EXPECT_EQ(om.texture_index(OpenMesh::FaceHandle(2)), 1);
  // Face 0's corner at vertex F(0, 1) carries UV row FUV(0, 1).
  for (const auto h : om.fh_range(OpenMesh::FaceHandle(0))) {
    if (om.to_vertex_handle(h).idx() != cube.F(0, 1)) continue;
    EXPECT_EQ(om.texcoord2D(h)[0], cube.UV(cube.FUV(0, 1), 0));
    EXPECT_EQ(om.texcoord2D(h)[1], cube.UV(cube.FUV(0, 1), 1));
  }

  const geometry::Mesh back = interop::from_openmesh(om, cube.materials);
  EXPECT_TRUE(back.V == cube.V);
  EXPECT_EQ(back.UV.rows(), 36);
  ASSERT_EQ(back.materials.size(), 2u);
  EXPECT_FALSE(back.materials[1].texture.empty());
  auvnet::test::expect_same_faces(cube, back, 0.0);
}

TEST(OpenMeshInterop, DefaultFloatMeshKeepsFloatPrecision) {
  const geometry::Mesh cube = auvnet::test::seamed_cube();
  const geometry::Mesh back = interop::from_openmesh(interop::to_openmesh<FloatMesh>(cube));
  auvnet::test::expect_same_faces(cube, back, 1e-6);
  ASSERT_EQ(back.materials.size(), 2u);  // default materials, one per texture index
  EXPECT_EQ(back.materials[1].name, "material_1");
}

TEST(OpenMeshInterop, NonManifoldFaceIsKeptOnCopiesOfItsVertices) {
  const geometry::Mesh fan = auvnet::test::three_faces_on_an_edge();
  const DoubleMesh om = interop::to_openmesh<DoubleMesh>(fan);
  EXPECT_EQ(om.n_faces(), 3u);
  EXPECT_EQ(om.n_vertices(), 8u);  // 5, and 3 copies for the third face
  const geometry::Mesh back = interop::from_openmesh(om, fan.materials);
  auvnet::test::expect_same_faces(fan, back, 0.0);
}

TEST(OpenMeshInterop, PlainOpenMeshAndMissingMaterials) {
  DoubleMesh om;
  const auto a = om.add_vertex({0, 0, 0}), b = om.add_vertex({1, 0, 0}), c = om.add_vertex({0, 1, 0});
  om.add_face(a, b, c);
  const geometry::Mesh plain = interop::from_openmesh(om);
  EXPECT_FALSE(plain.has_uvs());
  EXPECT_EQ(plain.FM(0), 0);
  EXPECT_EQ(plain.materials.size(), 1u);

  om.request_face_texture_index();
  om.set_texture_index(OpenMesh::FaceHandle(0), 2);
  EXPECT_THROW(interop::from_openmesh(om, std::vector<geometry::Material>(2)), geometry::GeometryError);
}

}  // namespace
