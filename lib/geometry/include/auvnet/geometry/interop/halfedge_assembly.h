#pragma once
// What converting to and from a halfedge mesh library (interop/openmesh.h, interop/cgal.h) does
// the same way whatever the library: adding the faces in order, with a way round the faces a
// halfedge structure refuses, and gathering a Mesh back corner by corner. Header-only, so that the
// geometry library itself never depends on OpenMesh or CGAL.
#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/mesh.h"

namespace auvnet::geometry::interop {

// Adds mesh.F's faces in their order, so face i of the result is face i of `mesh`.
//   vertices     one handle per row of mesh.V, made by the caller
//   add_vertex   (row) -> a new handle at that row's position
//   add_face     (std::array<Handle, 3>) -> whether the structure took the face
//   face_added   (face row, corner handles): called once per face, after it was taken
// A face that would make the surface non-manifold (three faces on an edge, a pinched vertex, a
// repeated corner) is refused by halfedge structures: it is added again on fresh copies of its
// three vertices, as OpenMesh's own file readers do, so it is kept but detached from its
// neighbours. Throws GeometryError if even that is refused.
template <class Handle, class AddVertex, class AddFace, class FaceAdded>
void add_faces_in_order(const Mesh& mesh, const std::vector<Handle>& vertices, AddVertex&& add_vertex,
                        AddFace&& add_face, FaceAdded&& face_added) {
  for (int f = 0; f < mesh.F.rows(); ++f) {
    std::array<Handle, 3> corners;
    for (int k = 0; k < 3; ++k) corners[k] = vertices[mesh.F(f, k)];
    if (!add_face(corners)) {
      for (int k = 0; k < 3; ++k) corners[k] = add_vertex(mesh.F(f, k));
      if (!add_face(corners)) throw GeometryError("face " + std::to_string(f) + " cannot be added to a halfedge mesh");
    }
    face_added(f, corners);
  }
}

// Builds a Mesh from a halfedge mesh's elements: vertices first, then faces with their corners'
// texture coordinates (equal coordinates share one UV row) and material index.
class MeshAssembly {
 public:
  void add_vertex(double x, double y, double z) { points_.push_back({x, y, z}); }
  int vertex_count() const { return static_cast<int>(points_.size()); }

  // One triangle on vertices added before; uv: the three corners' (u, v), or nullptr for none
  // (then no face of the mesh may have them). Throws GeometryError for a vertex index out of range.
  void add_face(const std::array<int, 3>& corners, const std::array<std::array<double, 2>, 3>* uv, int material) {
    for (int v : corners) {
      if (v < 0 || v >= vertex_count()) throw GeometryError("a face names a vertex the mesh does not hold");
    }
    faces_.push_back(corners);
    materials_.push_back(material);
    if (uv == nullptr) return;
    std::array<int, 3> rows{};
    for (int k = 0; k < 3; ++k) rows[k] = uv_row((*uv)[k]);
    face_uvs_.push_back(rows);
  }

  // The mesh. `materials`: one per material index used, or empty for plain default materials
  // ("material_K", white, untextured). Throws GeometryError when only some faces have UVs or a
  // face's material index has no material.
  Mesh finish(std::vector<Material> materials) && {
    if (!face_uvs_.empty() && face_uvs_.size() != faces_.size()) {
      throw GeometryError("texture coordinates on some faces only");
    }
    int used = 1;
    for (int m : materials_) {
      if (m < 0) throw GeometryError("negative material index " + std::to_string(m));
      used = std::max(used, m + 1);
    }
    if (materials.empty()) {
      for (int m = 0; m < used; ++m) {
        materials.emplace_back();
        materials.back().name = "material_" + std::to_string(m);
      }
    }
    if (static_cast<int>(materials.size()) < used) {
      throw GeometryError("material index " + std::to_string(used - 1) + " but " + std::to_string(materials.size()) +
                          " materials given");
    }
    Mesh mesh;
    mesh.V.resize(vertex_count(), 3);
    for (int v = 0; v < vertex_count(); ++v) mesh.V.row(v) << points_[v][0], points_[v][1], points_[v][2];
    mesh.F = rows_of(faces_);
    mesh.FUV = rows_of(face_uvs_);
    mesh.UV.resize(static_cast<int>(uvs_.size()), 2);
    for (int i = 0; i < mesh.UV.rows(); ++i) mesh.UV.row(i) << uvs_[i][0], uvs_[i][1];
    mesh.FM = Eigen::Map<const Eigen::VectorXi>(materials_.data(), static_cast<int>(materials_.size()));
    mesh.materials = std::move(materials);
    return mesh;
  }

 private:
  int uv_row(const std::array<double, 2>& uv) {
    const auto [it, added] = uv_rows_.emplace(uv, static_cast<int>(uvs_.size()));
    if (added) uvs_.push_back(uv);
    return it->second;
  }
  static Eigen::MatrixXi rows_of(const std::vector<std::array<int, 3>>& triples) {
    Eigen::MatrixXi m(static_cast<int>(triples.size()), 3);
    for (int i = 0; i < m.rows(); ++i) m.row(i) << triples[i][0], triples[i][1], triples[i][2];
    return m;
  }

  std::vector<std::array<double, 3>> points_;
  std::vector<std::array<int, 3>> faces_, face_uvs_;
  std::vector<int> materials_;
  std::vector<std::array<double, 2>> uvs_;
  std::map<std::array<double, 2>, int> uv_rows_;
};

}  // namespace auvnet::geometry::interop
