#pragma once
// Area-weighted colored surface sampling.
#include <cstdint>

#include "auvnet/geometry/mesh.h"
#include "auvnet/geometry/point_cloud.h"

namespace auvnet::geometry {

// Samples `count` points uniformly by area over the mesh. Normals are the file's normals
// interpolated and renormalised, or else the face normal (by the winding);
// colours are the material's texture, looked up bilinearly with wrap, times its diffuse colour.
// The same mesh, count and seed give identical points on every machine.
// Throws GeometryError when the mesh has no area.
PointCloud sample_surface(const Mesh& mesh, int count, std::uint64_t seed);

}  // namespace auvnet::geometry
