#pragma once
// auvnet Mesh <-> CGAL::Surface_mesh, for mesh tools built on CGAL. Header-only: include it where
// CGAL is available (Debian: libcgal-dev). Written against CGAL 5.5 (Debian 12), whose
// property_map() answers a (map, found) pair.
//
//   Mesh            CGAL::Surface_mesh<Point_3> (any kernel's Point_3)
//   V               vertex points
//   F               faces, in the same order (face i is Face_index(i) of a fresh Surface_mesh)
//   UV, FUV         halfedge property "h:uv" (Point_2: the corner at the halfedge's target), the
//                   form CGAL's parameterisation and seam meshes work with
//   FM              face property "f:material" (int)
//   materials       not held by the Surface_mesh: from_surface_mesh takes them back as an argument
#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <string>
#include <vector>

#include "auvnet/geometry/interop/halfedge_assembly.h"

namespace auvnet::geometry::interop {

inline const std::string kSurfaceMeshUv = "h:uv";
inline const std::string kSurfaceMeshMaterial = "f:material";

// The Surface_mesh of `mesh`, with the "h:uv" property when mesh.has_uvs() and "f:material"
// always. A face the halfedge structure refuses as non-manifold is kept on copies of its
// vertices. Throws GeometryError from check_mesh.
template <class Point3>
CGAL::Surface_mesh<Point3> to_surface_mesh(const Mesh& mesh) {
  check_mesh(mesh, "the mesh given to to_surface_mesh");
  using SurfaceMesh = CGAL::Surface_mesh<Point3>;
  using Point2 = typename CGAL::Kernel_traits<Point3>::Kernel::Point_2;
  using Vertex = typename SurfaceMesh::Vertex_index;
  using Face = typename SurfaceMesh::Face_index;
  SurfaceMesh out;
  auto material = out.template add_property_map<Face, int>(kSurfaceMeshMaterial, 0).first;
  typename SurfaceMesh::template Property_map<typename SurfaceMesh::Halfedge_index, Point2> uv_map;
  if (mesh.has_uvs()) uv_map = out.template add_property_map<typename SurfaceMesh::Halfedge_index, Point2>(kSurfaceMeshUv).first;

  auto add_vertex = [&](int row) { return out.add_vertex(Point3(mesh.V(row, 0), mesh.V(row, 1), mesh.V(row, 2))); };
  std::vector<Vertex> vertices;
  vertices.reserve(mesh.V.rows());
  for (int v = 0; v < mesh.V.rows(); ++v) vertices.push_back(add_vertex(v));

  Face face;
  auto add_face = [&](const std::array<Vertex, 3>& c) {
    face = out.add_face(c[0], c[1], c[2]);
    return face != SurfaceMesh::null_face();
  };
  auto face_added = [&](int f, const std::array<Vertex, 3>& corners) {
    material[face] = mesh.FM(f);
    if (!mesh.has_uvs()) return;
    for (const auto halfedge : CGAL::halfedges_around_face(out.halfedge(face), out)) {
      for (int k = 0; k < 3; ++k) {
        if (corners[k] != out.target(halfedge)) continue;
        uv_map[halfedge] = Point2(mesh.UV(mesh.FUV(f, k), 0), mesh.UV(mesh.FUV(f, k), 1));
      }
    }
  };
  add_faces_in_order(mesh, vertices, add_vertex, add_face, face_added);
  return out;
}

// The Mesh of a Surface_mesh (removed elements left out): UVs from "h:uv" and materials from
// "f:material" when it has them (else 0). `materials`: one per material index used, or empty for
// default ones. Throws GeometryError for a face that is not a triangle or an index without a material.
template <class Point3>
Mesh from_surface_mesh(const CGAL::Surface_mesh<Point3>& in, std::vector<Material> materials = {}) {
  using SurfaceMesh = CGAL::Surface_mesh<Point3>;
  using Point2 = typename CGAL::Kernel_traits<Point3>::Kernel::Point_2;
  const auto [uv_map, uvs] = in.template property_map<typename SurfaceMesh::Halfedge_index, Point2>(kSurfaceMeshUv);
  const auto [material, has_material] = in.template property_map<typename SurfaceMesh::Face_index, int>(kSurfaceMeshMaterial);

  MeshAssembly assembly;
  std::vector<int> row_of(in.number_of_vertices() + in.number_of_removed_vertices(), -1);
  for (const auto v : in.vertices()) {
    row_of[v.idx()] = assembly.vertex_count();
    const Point3& p = in.point(v);
    assembly.add_vertex(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  for (const auto f : in.faces()) {
    std::array<int, 3> corners{};
    std::array<std::array<double, 2>, 3> uv{};
    int k = 0;
    for (const auto halfedge : CGAL::halfedges_around_face(in.halfedge(f), in)) {
      if (k == 3) throw GeometryError("face " + std::to_string(f.idx()) + " of the Surface_mesh is not a triangle");
      corners[k] = row_of[in.target(halfedge).idx()];
      if (uvs) uv[k] = {CGAL::to_double(uv_map[halfedge].x()), CGAL::to_double(uv_map[halfedge].y())};
      ++k;
    }
    if (k != 3) throw GeometryError("face " + std::to_string(f.idx()) + " of the Surface_mesh is not a triangle");
    assembly.add_face(corners, uvs ? &uv : nullptr, has_material ? material[f] : 0);
  }
  return std::move(assembly).finish(std::move(materials));
}

}  // namespace auvnet::geometry::interop
