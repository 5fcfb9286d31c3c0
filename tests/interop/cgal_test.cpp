// auvnet Mesh <-> CGAL::Surface_mesh (interop/cgal.h): the "h:uv" and "f:material" property maps,
// face order, and the non-manifold faces a Surface_mesh refuses.
#include "auvnet/geometry/interop/cgal.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <gtest/gtest.h>

#include "round_trip_meshes.h"

namespace geometry = auvnet::geometry;
namespace interop = auvnet::geometry::interop;

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

TEST(CgalInterop, SeamedCubeRoundTripsThroughPropertyMaps) {
  const geometry::Mesh cube = auvnet::test::seamed_cube();
  const SurfaceMesh sm = interop::to_surface_mesh<Kernel::Point_3>(cube);
  ASSERT_EQ(sm.number_of_vertices(), 8u);
  ASSERT_EQ(sm.number_of_faces(), 12u);
  EXPECT_TRUE(CGAL::is_closed(sm));
  const auto [uv, has_uv] = sm.property_map<SurfaceMesh::Halfedge_index, Kernel::Point_2>("h:uv");
  const auto [material, has_material] = sm.property_map<SurfaceMesh::Face_index, int>("f:material");
  ASSERT_TRUE(has_uv && has_material);
  EXPECT_EQ(material[SurfaceMesh::Face_index(2)], 1);
  for (const auto h : CGAL::halfedges_around_face(sm.halfedge(SurfaceMesh::Face_index(0)), sm)) {
    if (static_cast<int>(sm.target(h).idx()) != cube.F(0, 1)) continue;
    EXPECT_EQ(uv[h], Kernel::Point_2(cube.UV(cube.FUV(0, 1), 0), cube.UV(cube.FUV(0, 1), 1)));
  }

  const geometry::Mesh back = interop::from_surface_mesh(sm, cube.materials);
  EXPECT_TRUE(back.V == cube.V);
  EXPECT_EQ(back.UV.rows(), 36);
  auvnet::test::expect_same_faces(cube, back, 0.0);
}

TEST(CgalInterop, NonManifoldFaceIsKeptOnCopiesOfItsVertices) {
  const geometry::Mesh fan = auvnet::test::three_faces_on_an_edge();
  const SurfaceMesh sm = interop::to_surface_mesh<Kernel::Point_3>(fan);
  EXPECT_EQ(sm.number_of_faces(), 3u);
  EXPECT_EQ(sm.number_of_vertices(), 8u);
  auvnet::test::expect_same_faces(fan, interop::from_surface_mesh(sm, fan.materials), 0.0);
}

TEST(CgalInterop, RemovedElementsAreLeftOut) {
  SurfaceMesh sm = interop::to_surface_mesh<Kernel::Point_3>(auvnet::test::seamed_cube());
  CGAL::Euler::remove_face(sm.halfedge(SurfaceMesh::Face_index(0)), sm);  // removed, not yet collected
  const geometry::Mesh back = interop::from_surface_mesh(sm);
  EXPECT_EQ(back.F.rows(), 11);
  EXPECT_EQ(back.V.rows(), 8);
  EXPECT_EQ(back.FM.maxCoeff(), 1);
  EXPECT_EQ(back.materials.size(), 2u);
}

}  // namespace
