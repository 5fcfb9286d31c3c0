#include "auvnet/geometry/surface_point.h"

#include <Eigen/Geometry>

#include "auvnet/geometry/texture_lookup.h"

namespace auvnet::geometry {

Eigen::Vector3d barycentric(const Mesh& mesh, Eigen::Index face, const Eigen::Vector3d& p) {
  const Eigen::Vector3d a = mesh.V.row(mesh.F(face, 0));
  const Eigen::Vector3d e1 = Eigen::Vector3d(mesh.V.row(mesh.F(face, 1))) - a;
  const Eigen::Vector3d e2 = Eigen::Vector3d(mesh.V.row(mesh.F(face, 2))) - a;
  const Eigen::Vector3d d = p - a;
  // The normal equations of d = s e1 + t e2.
  const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2);
  const double det = d11 * d22 - d12 * d12;
  if (!(det > 1e-30 * d11 * d22)) return Eigen::Vector3d::Constant(1.0 / 3.0);
  const double s = (d22 * e1.dot(d) - d12 * e2.dot(d)) / det;
  const double t = (d11 * e2.dot(d) - d12 * e1.dot(d)) / det;
  return {1.0 - s - t, s, t};
}

Eigen::Vector4f surface_color(const Mesh& mesh, Eigen::Index face, const Eigen::Vector3d& bary) {
  const Material& material = mesh.materials[static_cast<size_t>(mesh.FM[face])];
  if (material.texture.empty() || !mesh.has_uvs()) return material.diffuse;
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) uv += bary[k] * mesh.UV.row(mesh.FUV(face, k)).transpose();
  return lookup_bilinear(material.texture, uv.x(), uv.y()).cwiseProduct(material.diffuse);
}

Eigen::Vector3d surface_normal(const Mesh& mesh, Eigen::Index face, const Eigen::Vector3d& bary,
                               const Eigen::Vector3d& face_normal) {
  if (!mesh.has_normals()) return face_normal;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) n += bary[k] * mesh.N.row(mesh.FN(face, k)).transpose();
  const double length = n.norm();
  if (!(length > 1e-12)) return face_normal;
  return n / length;
}

Eigen::Vector3d face_normal(const Mesh& mesh, Eigen::Index face) {
  const Eigen::Vector3d a = mesh.V.row(mesh.F(face, 0));
  const Eigen::Vector3d b = mesh.V.row(mesh.F(face, 1));
  const Eigen::Vector3d c = mesh.V.row(mesh.F(face, 2));
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

}  // namespace auvnet::geometry
