#include "round_trip_meshes.h"

#include <gtest/gtest.h>

#include "test_meshes.h"

namespace auvnet::test {

geometry::Mesh seamed_cube() {
  geometry::Mesh cube = cube_with_textured_top(2);
  const int corners = static_cast<int>(cube.F.size());
  cube.UV.resize(corners, 2);
  cube.FUV.resize(cube.F.rows(), 3);
  for (int f = 0; f < cube.F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      cube.FUV(f, k) = 3 * f + k;
      cube.UV.row(3 * f + k) << 0.02 * f + 0.5 * cube.V(cube.F(f, k), 0), 0.03 * k + 0.5 * cube.V(cube.F(f, k), 1);
    }
  }
  return cube;
}

geometry::Mesh three_faces_on_an_edge() {
  geometry::Mesh mesh;
  mesh.V.resize(5, 3);
  mesh.V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1;
  mesh.F.resize(3, 3);
  mesh.F << 0, 1, 2, 1, 0, 3, 0, 1, 4;  // the third face on edge 0-1 makes it non-manifold
  mesh.UV = mesh.V.leftCols(2) * 0.25;
  mesh.UV.col(0).array() += 0.5;
  mesh.FUV = mesh.F;
  mesh.FM.resize(3);
  mesh.FM << 0, 1, 2;
  mesh.materials.resize(3);
  return mesh;
}

void expect_same_faces(const geometry::Mesh& original, const geometry::Mesh& back, double tolerance) {
  ASSERT_EQ(back.F.rows(), original.F.rows());
  ASSERT_EQ(back.has_uvs(), original.has_uvs());
  ASSERT_EQ(back.FM.size(), original.FM.size());
  for (int f = 0; f < original.F.rows(); ++f) {
    EXPECT_EQ(back.FM(f), original.FM(f)) << "face " << f;
    // The corner of `back` where this face starts in `original`.
    int shift = -1;
    for (int s = 0; s < 3; ++s) {
      if ((back.V.row(back.F(f, s)) - original.V.row(original.F(f, 0))).norm() <= tolerance) shift = s;
    }
    ASSERT_GE(shift, 0) << "face " << f << " lost its first corner";
    for (int k = 0; k < 3; ++k) {
      const int b = (k + shift) % 3;
      EXPECT_LE((back.V.row(back.F(f, b)) - original.V.row(original.F(f, k))).norm(), tolerance) << "face " << f;
      if (original.has_uvs()) {
        EXPECT_LE((back.UV.row(back.FUV(f, b)) - original.UV.row(original.FUV(f, k))).norm(), tolerance)
            << "face " << f << " corner " << k;
      }
    }
  }
}

}  // namespace auvnet::test
