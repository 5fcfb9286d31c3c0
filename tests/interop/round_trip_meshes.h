#pragma once
// Meshes for the interop round trips (OpenMesh, CGAL Surface_mesh) and the comparison both use.
#include "auvnet/geometry/mesh.h"

namespace auvnet::test {

// test::cube_with_textured_top's cube, but every face corner with UVs of its own (36 UV rows, a
// seam on every edge) and two materials: a closed manifold surface.
geometry::Mesh seamed_cube();

// Three triangles on one edge (non-manifold) with UVs and materials 0, 1, 2.
geometry::Mesh three_faces_on_an_edge();

// Expects `back` to be `original` again: the same faces in the same order, each with the same
// material and, corner by corner (a face may start at another of its corners), the same position
// and UV within `tolerance`. Vertices may have been duplicated (non-manifold faces).
void expect_same_faces(const geometry::Mesh& original, const geometry::Mesh& back, double tolerance);

}  // namespace auvnet::test
