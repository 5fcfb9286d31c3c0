#pragma once
// The attributes of a mesh at a point of one of its faces, given by barycentric coordinates.
#include <Eigen/Core>

#include "auvnet/geometry/mesh.h"

namespace auvnet::geometry {

// Barycentric coordinates of p with respect to triangle `face` (p projected onto its plane);
// (1/3, 1/3, 1/3) for a degenerate triangle.
Eigen::Vector3d barycentric(const Mesh& mesh, Eigen::Index face, const Eigen::Vector3d& p);

// RGBA in [0, 1]: the face material's texture, looked up bilinearly with wrap, times its diffuse
// colour; the diffuse colour alone when the material or the mesh has no texture.
Eigen::Vector4f surface_color(const Mesh& mesh, Eigen::Index face, const Eigen::Vector3d& bary);

// Unit normal: the file's normals interpolated and renormalised, or else `face_normal`.
Eigen::Vector3d surface_normal(const Mesh& mesh, Eigen::Index face, const Eigen::Vector3d& bary,
                               const Eigen::Vector3d& face_normal);

// Unit normal of the face by its winding (zero for a degenerate face).
Eigen::Vector3d face_normal(const Mesh& mesh, Eigen::Index face);

}  // namespace auvnet::geometry
