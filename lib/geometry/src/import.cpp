#include "auvnet/geometry/import.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "auvnet/geometry/error.h"
#include "gltf_checks.h"
#include "obj_checks.h"
#include "ply_checks.h"

namespace fs = std::filesystem;

namespace auvnet::geometry {

namespace {

// Any image OpenCV decodes, to 8-bit RGBA.
cv::Mat to_rgba8(const cv::Mat& image) {
  cv::Mat eight = image;
  if (image.depth() == CV_16U) image.convertTo(eight, CV_8U, 1.0 / 257.0);
  cv::Mat rgba;
  switch (eight.channels()) {
    case 1: cv::cvtColor(eight, rgba, cv::COLOR_GRAY2RGBA); break;
    case 3: cv::cvtColor(eight, rgba, cv::COLOR_BGR2RGBA); break;
    case 4: cv::cvtColor(eight, rgba, cv::COLOR_BGRA2RGBA); break;
    default: return {};
  }
  return rgba;
}

// An embedded texture (GLB, FBX): compressed bytes or raw BGRA texels.
cv::Mat decode_embedded(const aiTexture& texture) {
  if (texture.mHeight == 0) {
    const cv::Mat bytes(1, static_cast<int>(texture.mWidth), CV_8U, texture.pcData);
    const cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    return decoded.empty() ? decoded : to_rgba8(decoded);
  }
  const cv::Mat bgra(static_cast<int>(texture.mHeight), static_cast<int>(texture.mWidth), CV_8UC4,
                     texture.pcData);
  return to_rgba8(bgra);
}

// A texture path as written in a material file, resolved against the model's folder. Paths
// written on Windows (backslashes) or pointing elsewhere fall back to the bare file name.
fs::path resolve_texture_path(const std::string& written, const fs::path& model_dir) {
  std::string portable = written;
  std::replace(portable.begin(), portable.end(), '\\', '/');
  const fs::path as_given = fs::path(portable).is_absolute() ? fs::path(portable) : model_dir / portable;
  // A name the system refuses (a component over 255 bytes) is a file that is not there, as to
  // Assimp, not an exception (fuzz/regressions/obj).
  std::error_code refused;
  if (fs::exists(as_given, refused)) return as_given;
  const fs::path beside = model_dir / fs::path(portable).filename();
  return fs::exists(beside, refused) ? beside : as_given;
}

std::string texture_reference(const aiMaterial& material) {
  aiString path;
  for (aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}) {
    if (material.GetTextureCount(type) > 0 && material.GetTexture(type, 0, &path) == AI_SUCCESS) {
      return path.C_Str();
    }
  }
  return {};
}

Material convert_material(const aiScene& scene, const aiMaterial& source, const fs::path& model,
                          const ImportOptions& options) {
  Material material;
  aiString name;
  if (source.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) material.name = name.C_Str();
  aiColor4D colour(1, 1, 1, 1);
  if (source.Get(AI_MATKEY_BASE_COLOR, colour) == AI_SUCCESS ||
      source.Get(AI_MATKEY_COLOR_DIFFUSE, colour) == AI_SUCCESS) {
    material.diffuse = {colour.r, colour.g, colour.b, colour.a};
  }
  float opacity = 1.0f;
  if (source.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS) material.diffuse[3] *= opacity;

  const std::string reference = texture_reference(source);
  auto warn = [&](const std::string& message) {
    if (options.warn) options.warn(model.string() + ": " + message);
  };
  if (reference.empty()) {
    if (!options.texture_override.empty()) {
      material.texture_path = options.texture_override;
      material.texture = load_texture_rgba(options.texture_override);
    }
    return material;
  }
  if (const aiTexture* embedded = scene.GetEmbeddedTexture(reference.c_str())) {
    material.texture = decode_embedded(*embedded);
    material.texture_path = model;
    if (material.texture.empty()) warn("embedded texture '" + reference + "' cannot be decoded; using the material colour");
    return material;
  }
  const fs::path file = resolve_texture_path(reference, model.parent_path());
  std::error_code refused;
  if (!fs::exists(file, refused)) {
    warn("texture '" + reference + "' of material '" + material.name +
         "' not found; using the material colour");
    return material;
  }
  try {
    material.texture = load_texture_rgba(file);
    material.texture_path = file;
  } catch (const GeometryError& error) {
    warn(std::string(error.what()) + "; using the material colour");
  }
  return material;
}

// Gathers the triangles of the scene graph with node transforms applied, welding vertices at
// identical positions (Assimp splits them wherever UVs or normals differ).
class MeshBuilder {
 public:
  MeshBuilder(const aiScene& scene, const fs::path& path) : scene_(scene), path_(path) {}

  void add_node(const aiNode& node, const aiMatrix4x4& parent) {
    const aiMatrix4x4 transform = parent * node.mTransformation;
    aiMatrix3x3 normal_transform(transform);
    normal_transform.Inverse().Transpose();
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      add_mesh(*scene_.mMeshes[node.mMeshes[i]], transform, normal_transform);
    }
    for (unsigned i = 0; i < node.mNumChildren; ++i) add_node(*node.mChildren[i], transform);
  }

  // Keeps only the materials some face uses (importers add defaults nobody references).
  Mesh finish(const std::vector<Material>& all_materials) {
    fill_missing_corners();
    std::vector<Material> materials;
    std::map<int, int> renumbered;
    for (int& m : face_materials_) {
      const auto [it, added] = renumbered.emplace(m, static_cast<int>(materials.size()));
      if (added) materials.push_back(all_materials.at(static_cast<size_t>(m)));
      m = it->second;
    }
    Mesh mesh;
    mesh.V = to_matrix(positions_);
    mesh.F = to_matrix(faces_);
    if (any_uvs_) {
      mesh.UV.resize(static_cast<Eigen::Index>(uvs_.size()), 2);
      for (size_t i = 0; i < uvs_.size(); ++i) mesh.UV.row(static_cast<Eigen::Index>(i)) << uvs_[i][0], uvs_[i][1];
      mesh.FUV = to_matrix(face_uvs_);
    }
    if (any_normals_) {
      mesh.N = to_matrix(normals_);
      mesh.FN = to_matrix(face_normals_);
    }
    mesh.FM = Eigen::Map<const Eigen::VectorXi>(face_materials_.data(),
                                                static_cast<Eigen::Index>(face_materials_.size()));
    mesh.materials = materials.empty() ? std::vector<Material>(1) : std::move(materials);
    return mesh;
  }

 private:
  using Row3d = std::array<double, 3>;
  using Row3i = std::array<int, 3>;

  void add_mesh(const aiMesh& source, const aiMatrix4x4& transform, const aiMatrix3x3& normal_transform) {
    if (!(source.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) return;
    std::vector<int> welded(source.mNumVertices);
    for (unsigned v = 0; v < source.mNumVertices; ++v) {
      const aiVector3D p = transform * source.mVertices[v];
      // Checked here, not later: NaN keys would break the ordering of the welding map.
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        throw GeometryError(path_.string() + ": vertex coordinates are NaN or infinite");
      }
      const Row3d key{p.x, p.y, p.z};
      const auto [it, inserted] = vertex_ids_.emplace(key, static_cast<int>(positions_.size()));
      if (inserted) positions_.push_back(key);
      welded[v] = it->second;
    }
    const bool has_uvs = source.HasTextureCoords(0);
    const bool has_normals = source.HasNormals();
    any_uvs_ |= has_uvs;
    any_normals_ |= has_normals;
    const int uv_base = static_cast<int>(uvs_.size());
    const int normal_base = static_cast<int>(normals_.size());
    if (has_uvs) {
      for (unsigned v = 0; v < source.mNumVertices; ++v) {
        uvs_.push_back({source.mTextureCoords[0][v].x, source.mTextureCoords[0][v].y});
      }
    }
    if (has_normals) {
      for (unsigned v = 0; v < source.mNumVertices; ++v) {
        aiVector3D n = normal_transform * source.mNormals[v];
        // A NaN normal (in the file, or from a singular node transform) says nothing: 0, so
        // it neither flips the winding nor reaches a written file as NaN.
        if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) n = aiVector3D(0, 0, 0);
        normals_.push_back({n.x, n.y, n.z});
      }
    }
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
      const aiFace& face = source.mFaces[f];
      if (face.mNumIndices != 3) continue;
      std::array<unsigned, 3> idx{face.mIndices[0], face.mIndices[1], face.mIndices[2]};
      // Many game meshes are wound clockwise while their normals point out: where a file gives
      // normals, they decide which side is outside, and the winding is made to agree.
      if (has_normals && winding_disagrees(idx, welded, normal_base)) std::swap(idx[1], idx[2]);
      faces_.push_back({welded[idx[0]], welded[idx[1]], welded[idx[2]]});
      // Corners without UVs or normals point at index -1, patched in fill_missing_corners().
      face_uvs_.push_back(has_uvs ? Row3i{uv_base + int(idx[0]), uv_base + int(idx[1]), uv_base + int(idx[2])}
                                  : Row3i{-1, -1, -1});
      face_normals_.push_back(has_normals ? Row3i{normal_base + int(idx[0]), normal_base + int(idx[1]),
                                                  normal_base + int(idx[2])}
                                          : Row3i{-1, -1, -1});
      face_materials_.push_back(static_cast<int>(source.mMaterialIndex));
    }
  }

  // True when the triangle's winding normal points away from its corner normals.
  bool winding_disagrees(const std::array<unsigned, 3>& idx, const std::vector<int>& welded, int normal_base) const {
    Eigen::Vector3d corner[3], normal_sum = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      corner[k] = Eigen::Vector3d(positions_[static_cast<size_t>(welded[idx[k]])].data());
      normal_sum += Eigen::Vector3d(normals_[static_cast<size_t>(normal_base) + idx[k]].data());
    }
    return (corner[1] - corner[0]).cross(corner[2] - corner[0]).dot(normal_sum) < 0.0;
  }

  // Meshes of one file may differ in what they carry: faces without UVs get a UV at the origin,
  // faces without normals get their face normal at each corner.
  void fill_missing_corners() {
    if (any_uvs_) {
      const int origin = static_cast<int>(uvs_.size());
      bool used = false;
      for (auto& corners : face_uvs_) {
        if (corners[0] < 0) corners = {origin, origin, origin}, used = true;
      }
      if (used) uvs_.push_back({0.0, 0.0});
    }
    if (any_normals_) {
      for (size_t f = 0; f < faces_.size(); ++f) {
        if (face_normals_[f][0] >= 0) continue;
        const Eigen::Vector3d a(positions_[faces_[f][0]].data());
        const Eigen::Vector3d b(positions_[faces_[f][1]].data());
        const Eigen::Vector3d c(positions_[faces_[f][2]].data());
        const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
        const int id = static_cast<int>(normals_.size());
        normals_.push_back({n.x(), n.y(), n.z()});
        face_normals_[f] = {id, id, id};
      }
    }
  }

  template <typename T>
  static Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> to_matrix(const std::vector<std::array<T, 3>>& rows) {
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> m(static_cast<Eigen::Index>(rows.size()), 3);
    for (size_t i = 0; i < rows.size(); ++i) {
      for (int j = 0; j < 3; ++j) m(static_cast<Eigen::Index>(i), j) = rows[i][j];
    }
    return m;
  }

  const aiScene& scene_;
  const fs::path& path_;
  std::map<Row3d, int> vertex_ids_;
  std::vector<Row3d> positions_;
  std::vector<Row3i> faces_;
  std::vector<std::array<double, 2>> uvs_;
  std::vector<Row3i> face_uvs_;
  std::vector<Row3d> normals_;
  std::vector<Row3i> face_normals_;
  std::vector<int> face_materials_;
  bool any_uvs_ = false;
  bool any_normals_ = false;
};

}  // namespace

cv::Mat load_texture_rgba(const fs::path& path) {
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw GeometryError(path.string() + ": cannot read the image");
  cv::Mat rgba = to_rgba8(image);
  if (rgba.empty()) throw GeometryError(path.string() + ": unsupported image channel count");
  return rgba;
}

bool is_mesh_extension(const std::string& extension) {
  std::string e;
  for (char c : extension) e += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const char* const known[] = {".obj", ".gltf", ".glb", ".ply", ".off", ".fbx", ".ac",
                                      ".ac3d", ".stl", ".dae", ".3ds", ".x3d", ".blend"};
  return std::find(std::begin(known), std::end(known), e) != std::end(known);
}

Mesh load_mesh(const fs::path& path, const ImportOptions& options) {
  if (!fs::is_regular_file(path)) throw GeometryError(path.string() + ": no such file");
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (extension == ".obj") check_obj_text(path, options.warn);
  if (extension == ".ply") check_ply(path);
  if (extension == ".gltf" || extension == ".glb") check_gltf_json(path);
  Assimp::Importer importer;
  // Drop points and lines; keep only triangles.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(path.string(), flags);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw GeometryError(path.string() + ": cannot import (" + importer.GetErrorString() + ")");
  }
  std::vector<Material> materials;
  for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
    materials.push_back(convert_material(*scene, *scene->mMaterials[i], path, options));
  }
  if (materials.empty()) materials.emplace_back();  // formats without materials (PLY, OFF)
  MeshBuilder builder(*scene, path);
  builder.add_node(*scene->mRootNode, aiMatrix4x4());
  Mesh mesh = builder.finish(materials);
  check_mesh(mesh, path.string());
  return mesh;
}

}  // namespace auvnet::geometry
