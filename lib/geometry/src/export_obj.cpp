#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/export.h"

namespace fs = std::filesystem;

namespace auvnet::geometry {

namespace {

fs::path texture_file_name(const Mesh& mesh, size_t k, const fs::path& obj) {
  const Material& material = mesh.materials[k];
  if (!material.texture_path.empty()) return material.texture_path.filename();
  return obj.stem().string() + "-" + std::to_string(k) + ".png";
}

std::string material_library(const Mesh& mesh, const fs::path& obj) {
  std::ostringstream mtl;
  mtl << "# written by auvnet\n";
  for (size_t k = 0; k < mesh.materials.size(); ++k) {
    const Material& m = mesh.materials[k];
    mtl << "\nnewmtl m" << k << "\n";
    mtl << fmt::format("Kd {:.6g} {:.6g} {:.6g}\nd {:.6g}\nKa 0 0 0\nKs 0 0 0\nillum 1\n", m.diffuse[0],
                       m.diffuse[1], m.diffuse[2], m.diffuse[3]);
    if (!m.texture.empty()) {
      const std::string png = texture_file_name(mesh, k, obj).string();
      mtl << "map_Kd " << png << "\n";
      // Translucent texels (glass): let viewers that read map_d use the texture's alpha.
      mtl << "map_d " << png << "\n";
    }
  }
  return mtl.str();
}

std::string obj_text(const Mesh& mesh, const fs::path& obj) {
  std::string text = "# written by auvnet\nmtllib " + obj.stem().string() + ".mtl\n";
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    text += fmt::format("v {:.7g} {:.7g} {:.7g}\n", mesh.V(i, 0), mesh.V(i, 1), mesh.V(i, 2));
  }
  const bool uvs = mesh.has_uvs(), normals = mesh.has_normals();
  if (uvs) {
    for (Eigen::Index i = 0; i < mesh.UV.rows(); ++i) text += fmt::format("vt {:.7g} {:.7g}\n", mesh.UV(i, 0), mesh.UV(i, 1));
  }
  if (normals) {
    for (Eigen::Index i = 0; i < mesh.N.rows(); ++i) {
      text += fmt::format("vn {:.6g} {:.6g} {:.6g}\n", mesh.N(i, 0), mesh.N(i, 1), mesh.N(i, 2));
    }
  }
  // Faces grouped by material, each group in the mesh's face order.
  for (size_t k = 0; k < mesh.materials.size(); ++k) {
    text += "usemtl m" + std::to_string(k) + "\n";
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      if (mesh.FM.size() == mesh.F.rows() ? mesh.FM[f] != static_cast<int>(k) : k != 0) continue;
      text += "f";
      for (int c = 0; c < 3; ++c) {
        text += " " + std::to_string(mesh.F(f, c) + 1);
        if (uvs && normals) {
          text += "/" + std::to_string(mesh.FUV(f, c) + 1) + "/" + std::to_string(mesh.FN(f, c) + 1);
        } else if (uvs) {
          text += "/" + std::to_string(mesh.FUV(f, c) + 1);
        } else if (normals) {
          text += "//" + std::to_string(mesh.FN(f, c) + 1);
        }
      }
      text += "\n";
    }
  }
  return text;
}

}  // namespace

void write_obj(const fs::path& obj, const Mesh& mesh) {
  check_mesh(mesh, obj.string());  // no "nan" coordinates, no index past its array
  for (size_t k = 0; k < mesh.materials.size(); ++k) {
    if (!mesh.materials[k].texture.empty()) {
      write_png_rgba(obj.parent_path() / texture_file_name(mesh, k, obj), mesh.materials[k].texture);
    }
  }
  write_text_atomically(fs::path(obj).replace_extension(".mtl"), material_library(mesh, obj));
  write_text_atomically(obj, obj_text(mesh, obj));
}

}  // namespace auvnet::geometry
