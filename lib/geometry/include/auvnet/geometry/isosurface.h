#pragma once
// A scalar field on a voxel grid turned into a triangle mesh (marching tetrahedra): the
// single-view reconstruction's occupancy field as a shape.
#include <vector>

#include "auvnet/geometry/mesh.h"

namespace auvnet::geometry {

// The level set where the field crosses `level`, inside being where it is above.
//   values      resolution^3 samples at the voxel centres of a VoxelGrid (voxelize.h), row-major as
//               [x][y][z]: voxel i's centre is -0.5 + (i + 0.5) / resolution on each axis
//   resolution  at least 2
//   level       the field's value on the surface (a sample equal to it is outside)
// returns
//   V   #V by 3 positions in [-0.5, 0.5]^3, linearly interpolated along the grid's edges, one per
//       crossed edge and shared by its faces
//   F   #F by 3 triangles, counter-clockwise seen from outside (normals towards lower values)
//   FM  zeros, with one default material; no UVs, no normals
// Everything beyond the grid is outside: a shape that reaches the border is closed there, on the
// grid's outer faces (±0.5, halfway to the next voxel centre). So the mesh is always a closed,
// consistently oriented manifold (every edge in exactly two faces); a sample exactly equal to
// `level` puts several vertices on that sample, giving zero-area faces. No crossing (the whole
// field on one side) gives an empty mesh: no vertices, no faces. The same input gives the same
// mesh bit for bit.
// Throws GeometryError when resolution < 2, values.size() != resolution^3, or a value or the level
// is NaN or infinite.
Mesh isosurface(const std::vector<float>& values, int resolution, float level);

}  // namespace auvnet::geometry
