#include "auvnet/texture/transfer.h"

#include <algorithm>
#include <map>

#include "auvnet/common/names.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/import.h"
#include "auvnet/texture/error.h"

namespace fs = std::filesystem;

namespace auvnet::texture {

namespace {

geometry::Mesh load_exported(const fs::path& obj) {
  if (!fs::exists(obj)) throw TextureError(obj.string() + ": no exported mesh (run auv-export first)");
  try {
    return geometry::load_mesh(obj);
  } catch (const geometry::GeometryError& e) {
    throw TextureError(e.what());
  }
}

// The chart image `image_name` of shape `texture` as a material.
geometry::Material chart_material(const fs::path& exports, const std::string& texture, const fs::path& image_name,
                                  const fs::path& asking) {
  const fs::path image = exports / texture / image_name;
  if (image_name.empty() || !fs::exists(image)) {
    throw TextureError(image.string() + ": no chart image to transfer onto " + asking.string());
  }
  geometry::Material material;
  material.name = texture + "-" + image_name.stem().string();
  try {
    material.texture = geometry::load_texture_rgba(image);
  } catch (const geometry::GeometryError& e) {
    throw TextureError(e.what());
  }
  material.texture_path = image;
  return material;
}

}  // namespace

geometry::Mesh transfer(const fs::path& exports, const std::string& geometry, const std::string& texture) {
  const fs::path obj = exports / geometry / "model.obj";
  geometry::Mesh mesh = load_exported(obj);
  // Each chart's material names its image (chart-K.png); take the other shape's image of it.
  for (geometry::Material& material : mesh.materials) {
    material = chart_material(exports, texture, material.texture_path.filename(), obj);
  }
  return mesh;
}

void append_mesh(geometry::Mesh& whole, const geometry::Mesh& part, const Eigen::Vector3d& offset) {
  auto stack = [](auto& a, const auto& b) {
    std::decay_t<decltype(a)> both(a.rows() + b.rows(), b.cols());
    if (a.rows() > 0) both.topRows(a.rows()) = a;
    both.bottomRows(b.rows()) = b;
    a = both;
  };
  const int v = static_cast<int>(whole.V.rows()), uv = static_cast<int>(whole.UV.rows());
  const int n = static_cast<int>(whole.N.rows());
  const bool had_faces = whole.F.rows() > 0;
  // UVs and normals survive only when every part has them.
  const bool uvs = part.has_uvs() && (!had_faces || whole.has_uvs());
  const bool normals = part.has_normals() && (!had_faces || whole.has_normals());
  stack(whole.V, Eigen::MatrixXd(part.V.rowwise() + offset.transpose()));
  stack(whole.F, Eigen::MatrixXi(part.F.array() + v));
  if (uvs) {
    stack(whole.UV, part.UV);
    stack(whole.FUV, Eigen::MatrixXi(part.FUV.array() + uv));
  } else {
    whole.UV.resize(0, 2), whole.FUV.resize(0, 3);
  }
  if (normals) {
    stack(whole.N, part.N);
    stack(whole.FN, Eigen::MatrixXi(part.FN.array() + n));
  } else {
    whole.N.resize(0, 3), whole.FN.resize(0, 3);
  }
  stack(whole.FM, part.FM.size() == part.F.rows() ? part.FM : Eigen::VectorXi::Zero(part.F.rows()));
}

std::vector<std::string> exported_shapes(const fs::path& exports) {
  if (!fs::is_directory(exports)) throw TextureError(exports.string() + ": no such folder of exported shapes");
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(exports)) {
    if (fs::exists(entry.path() / "model.obj")) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

void check_exported(const fs::path& exports, const std::vector<std::string>& names, const std::string& what) {
  if (names.empty()) return;  // nothing to look for, the folder may not exist yet
  const std::string problem =
      unknown_name_message(names, exported_shapes(exports), what + " shape", "the shapes exported into " + exports.string());
  if (!problem.empty()) throw TextureError(problem);
}

geometry::Mesh transfer_grid(const fs::path& exports, const std::vector<std::string>& geometries,
                             const std::vector<std::string>& textures) {
  check_exported(exports, geometries, "geometry");
  check_exported(exports, textures, "texture");
  std::vector<geometry::Mesh> shapes;
  double extent = 0.0;
  for (const std::string& name : geometries) {
    shapes.push_back(load_exported(exports / name / "model.obj"));
    extent = std::max(extent, (shapes.back().V.colwise().maxCoeff() - shapes.back().V.colwise().minCoeff()).maxCoeff());
  }
  const double spacing = 1.25 * extent;
  geometry::Mesh grid;
  std::map<std::string, int> material_of;  // "TEXTURE/chart-K.png" -> index in grid.materials
  for (size_t r = 0; r < geometries.size(); ++r) {
    for (size_t c = 0; c < textures.size(); ++c) {
      geometry::Mesh hybrid = shapes[r];
      Eigen::VectorXi remap(static_cast<Eigen::Index>(hybrid.materials.size()));
      for (size_t k = 0; k < hybrid.materials.size(); ++k) {
        const fs::path image = hybrid.materials[k].texture_path.filename();
        const std::string key = textures[c] + "/" + image.string();
        if (!material_of.count(key)) {
          geometry::Material material = chart_material(exports, textures[c], image, exports / geometries[r]);
          material.texture_path = textures[c] + "-" + image.string();  // unique beside the grid's OBJ
          material_of[key] = static_cast<int>(grid.materials.size());
          grid.materials.push_back(material);
        }
        remap[static_cast<Eigen::Index>(k)] = material_of[key];
      }
      for (Eigen::Index f = 0; f < hybrid.F.rows(); ++f) hybrid.FM[f] = remap[hybrid.FM[f]];
      append_mesh(grid, hybrid, Eigen::Vector3d(spacing * c, -spacing * r, 0.0));
    }
  }
  return grid;
}

}  // namespace auvnet::texture
