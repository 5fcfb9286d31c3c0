// Example for mesh tools built on OpenMesh: take one shape exported by auv-export and carry on in
// OpenMesh with its aligned UVs. auv-export writes EXPORT/NAME/model.obj with one material (and
// texture image chart-K.png) per chart; here that mesh becomes an OpenMesh TriMesh whose halfedge
// texture coordinates are the aligned UVs and whose face texture index is the chart's material.
// It then reports each chart's faces and UV box through OpenMesh alone, and writes the mesh with
// OpenMesh's own OBJ writer (OUT.obj, texture coordinates per face corner).
//   openmesh_aligned_uvs EXPORT/NAME OUT.obj
#include <OpenMesh/Core/IO/MeshIO.hh>  // before any OpenMesh mesh type, as OpenMesh requires

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <vector>

#include "auvnet/geometry/import.h"
#include "auvnet/geometry/interop/openmesh.h"

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

namespace {

struct ChartSummary {
  int faces = 0;
  float lo[2] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max()};
  float hi[2] = {std::numeric_limits<float>::lowest(), std::numeric_limits<float>::lowest()};
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: openmesh_aligned_uvs EXPORT/NAME OUT.obj\n");
    return 2;
  }
  try {
    const std::filesystem::path shape_dir = argv[1];
    // 1. auv-export's mesh, read by the library (materials, textures and UVs as exported).
    const auvnet::geometry::Mesh exported = auvnet::geometry::load_mesh(shape_dir / "model.obj");
    if (!exported.has_uvs()) throw std::runtime_error((shape_dir / "model.obj").string() + " has no UVs");

    // 2. Into OpenMesh: aligned UVs on the halfedges, the chart's material index on each face.
    TriMesh mesh = auvnet::geometry::interop::to_openmesh<TriMesh>(exported);

    // 3. From here on only OpenMesh: each chart's faces and the box its UVs cover.
    std::vector<ChartSummary> charts(exported.materials.size());
    for (const auto face : mesh.faces()) {
      ChartSummary& chart = charts.at(mesh.texture_index(face));
      ++chart.faces;
      for (const auto halfedge : face.halfedges()) {
        const TriMesh::TexCoord2D uv = mesh.texcoord2D(halfedge);
        for (int axis = 0; axis < 2; ++axis) {
          chart.lo[axis] = std::min(chart.lo[axis], uv[axis]);
          chart.hi[axis] = std::max(chart.hi[axis], uv[axis]);
        }
      }
    }
    std::printf("%zu vertices, %zu faces in OpenMesh\n", mesh.n_vertices(), mesh.n_faces());
    for (size_t k = 0; k < charts.size(); ++k) {
      const auto& material = exported.materials[k];
      std::printf("material %s (%s): %d faces, uv [%.3f, %.3f] x [%.3f, %.3f]\n", material.name.c_str(),
                  material.texture_path.filename().string().c_str(), charts[k].faces, charts[k].lo[0],
                  charts[k].hi[0], charts[k].lo[1], charts[k].hi[1]);
    }

    // 4. OpenMesh's writer keeps the per-corner texture coordinates.
    if (!OpenMesh::IO::write_mesh(mesh, argv[2], OpenMesh::IO::Options::FaceTexCoord)) {
      throw std::runtime_error(std::string("OpenMesh could not write ") + argv[2]);
    }
    std::printf("wrote %s\n", argv[2]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
