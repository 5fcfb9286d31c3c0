#pragma once
// auvnet Mesh <-> OpenMesh triangle mesh, for mesh tools built on OpenMesh (Debian:
// libopenmesh-dev; link OpenMeshCore). Header-only: include it where OpenMesh is available.
//
//   Mesh            OpenMesh (any TriMesh_ArrayKernelT<Traits>, e.g. OpenMesh::TriMesh_ArrayKernelT<>)
//   V               vertex points (the traits' Point: float by default, use Vec3d traits to keep doubles)
//   F               faces, in the same order (face i is FaceHandle(i))
//   UV, FUV         halfedge texture coordinates (texcoord2D of the halfedge pointing to the corner)
//   FM              face texture index (OpenMesh's per-face material, as its OBJ reader sets it)
//   materials       not held by OpenMesh: from_openmesh takes them back as an argument
// Normals are not converted (OpenMesh computes its own: update_normals()).
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <array>
#include <vector>

#include "auvnet/geometry/interop/halfedge_assembly.h"

namespace auvnet::geometry::interop {

// The OpenMesh mesh of `mesh`, with halfedge texture coordinates when mesh.has_uvs() and face
// texture indices always. A face OpenMesh refuses as non-manifold is kept on copies of its
// vertices (OpenMesh reports it on its error stream). Throws GeometryError from check_mesh.
template <class OpenMeshT = OpenMesh::TriMesh_ArrayKernelT<>>
OpenMeshT to_openmesh(const Mesh& mesh) {
  check_mesh(mesh, "the mesh given to to_openmesh");
  using Point = typename OpenMeshT::Point;
  using Scalar = typename Point::value_type;
  using TexCoord = typename OpenMeshT::TexCoord2D;
  OpenMeshT out;
  out.request_face_texture_index();
  if (mesh.has_uvs()) out.request_halfedge_texcoords2D();
  auto add_vertex = [&](int row) {
    return out.add_vertex(Point(static_cast<Scalar>(mesh.V(row, 0)), static_cast<Scalar>(mesh.V(row, 1)),
                                static_cast<Scalar>(mesh.V(row, 2))));
  };
  std::vector<OpenMesh::VertexHandle> vertices;
  vertices.reserve(mesh.V.rows());
  for (int v = 0; v < mesh.V.rows(); ++v) vertices.push_back(add_vertex(v));

  OpenMesh::FaceHandle face;
  auto add_face = [&](const std::array<OpenMesh::VertexHandle, 3>& c) {
    face = out.add_face(c[0], c[1], c[2]);
    return face.is_valid();
  };
  auto face_added = [&](int f, const std::array<OpenMesh::VertexHandle, 3>& corners) {
    out.set_texture_index(face, mesh.FM(f));
    if (!mesh.has_uvs()) return;
    for (const auto halfedge : out.fh_range(face)) {
      const OpenMesh::VertexHandle corner = out.to_vertex_handle(halfedge);
      for (int k = 0; k < 3; ++k) {
        if (corners[k] != corner) continue;
        const auto uv = mesh.UV.row(mesh.FUV(f, k));
        out.set_texcoord2D(halfedge, TexCoord(static_cast<typename TexCoord::value_type>(uv(0)),
                                              static_cast<typename TexCoord::value_type>(uv(1))));
      }
    }
  };
  add_faces_in_order(mesh, vertices, add_vertex, add_face, face_added);
  return out;
}

// The Mesh of an OpenMesh triangle mesh (deleted elements left out): UVs from its halfedge texture
// coordinates if it has them, FM from its face texture indices if it has them (else 0).
// `materials`: one per texture index used, or empty for default ones. Throws GeometryError for a
// face that is not a triangle or a texture index without a material.
template <class OpenMeshT>
Mesh from_openmesh(const OpenMeshT& in, std::vector<Material> materials = {}) {
  MeshAssembly assembly;
  std::vector<int> row_of(in.n_vertices(), -1);
  for (const auto v : in.vertices()) {
    row_of[v.idx()] = assembly.vertex_count();
    const auto& p = in.point(v);
    assembly.add_vertex(p[0], p[1], p[2]);
  }
  const bool uvs = in.has_halfedge_texcoords2D();
  for (const auto f : in.faces()) {
    std::array<int, 3> corners{};
    std::array<std::array<double, 2>, 3> uv{};
    int k = 0;
    for (const auto halfedge : in.fh_range(f)) {
      if (k == 3) throw GeometryError("face " + std::to_string(f.idx()) + " of the OpenMesh mesh is not a triangle");
      corners[k] = row_of[in.to_vertex_handle(halfedge).idx()];
      if (uvs) {
        const auto& t = in.texcoord2D(halfedge);
        uv[k] = {static_cast<double>(t[0]), static_cast<double>(t[1])};
      }
      ++k;
    }
    if (k != 3) throw GeometryError("face " + std::to_string(f.idx()) + " of the OpenMesh mesh is not a triangle");
    assembly.add_face(corners, uvs ? &uv : nullptr, in.has_face_texture_index() ? in.texture_index(f) : 0);
  }
  return std::move(assembly).finish(std::move(materials));
}

}  // namespace auvnet::geometry::interop
