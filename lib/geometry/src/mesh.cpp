#include "auvnet/geometry/mesh.h"

#include <Eigen/Geometry>

#include "auvnet/geometry/error.h"

namespace auvnet::geometry {

Eigen::VectorXd face_areas(const Mesh& mesh) {
  Eigen::VectorXd areas(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0));
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1));
    const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2));
    areas[f] = 0.5 * (b - a).cross(c - a).norm();
  }
  return areas;
}

namespace {

void check_indices(const Eigen::MatrixXi& faces, Eigen::Index bound, const std::string& what,
                   const char* kind) {
  if (faces.size() > 0 && (faces.minCoeff() < 0 || faces.maxCoeff() >= bound)) {
    throw GeometryError(what + ": " + kind + " index out of range");
  }
}

}  // namespace

void check_mesh(const Mesh& mesh, const std::string& what) {
  if (mesh.F.rows() == 0) throw GeometryError(what + ": no faces");
  if (mesh.V.cols() != 3 || mesh.F.cols() != 3) {
    throw GeometryError(what + ": vertices and faces must have 3 columns");
  }
  if (!mesh.V.allFinite()) throw GeometryError(what + ": vertex coordinates are NaN or infinite");
  // A NaN texture coordinate or normal would be written out as "nan" (or read back as 0 by
  // some parsers): refused wherever a mesh enters or leaves.
  if (mesh.has_uvs() && !mesh.UV.allFinite()) throw GeometryError(what + ": texture coordinates are NaN or infinite");
  if (mesh.has_normals() && !mesh.N.allFinite()) throw GeometryError(what + ": normals are NaN or infinite");
  check_indices(mesh.F, mesh.V.rows(), what, "vertex");
  if (mesh.has_uvs()) check_indices(mesh.FUV, mesh.UV.rows(), what, "texture coordinate");
  if (mesh.has_normals()) check_indices(mesh.FN, mesh.N.rows(), what, "normal");
  if (mesh.FM.size() != mesh.F.rows() || mesh.materials.empty() || mesh.FM.minCoeff() < 0 ||
      mesh.FM.maxCoeff() >= static_cast<int>(mesh.materials.size())) {
    throw GeometryError(what + ": face materials missing or out of range");
  }
  if (!(face_areas(mesh).sum() > 0.0)) throw GeometryError(what + ": the surface has zero area");
}

}  // namespace auvnet::geometry
