#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/export.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace auvnet::geometry {

namespace {

// glTF constants (glTF 2.0 specification, Sec. 5).
constexpr int kFloat = 5126, kUnsignedInt = 5125, kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr int kLinear = 9729, kLinearMipmapLinear = 9987, kClampToEdge = 33071;

// The BIN chunk, built up view by view (each 4-byte aligned, as accessors require).
struct Binary {
  std::vector<unsigned char> bytes;
  json views = json::array();

  int add(const void* data, size_t size, int target) {
    while (bytes.size() % 4) bytes.push_back(0);
    json view = {{"buffer", 0}, {"byteOffset", bytes.size()}, {"byteLength", size}};
    if (target) view["target"] = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), begin, begin + size);
    views.push_back(view);
    return static_cast<int>(views.size()) - 1;
  }
};

bool translucent(const Material& material) {
  if (material.diffuse[3] < 1.0f) return true;
  if (material.texture.empty()) return false;
  double lowest = 255.0;
  cv::minMaxLoc(material.texture.reshape(1, static_cast<int>(material.texture.total())).col(3), &lowest);
  return lowest < 255.0;
}

// glTF requires unit normals. A corner normal of zero length (meshes with degenerate faces have
// them) takes its face's normal; a face without area has none, and any unit vector will do, as
// nothing of such a face is ever shaded.
Eigen::Vector3f unit_normal(const Mesh& mesh, Eigen::Index f, const Eigen::Vector3d& given) {
  const double length = given.norm();
  if (length > 1e-12 && std::isfinite(length)) return (given / length).cast<float>();
  const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
  const Eigen::Vector3d face = (b - a).cross(c - a);
  const double area = face.norm();
  if (area > 0.0 && std::isfinite(area)) return (face / area).cast<float>();
  return Eigen::Vector3f::UnitZ();
}

}  // namespace

void write_glb(const fs::path& glb, const Mesh& mesh) {
  check_mesh(mesh, glb.string());
  const bool uvs = mesh.has_uvs(), normals = mesh.has_normals();
  json gltf = {{"asset", {{"version", "2.0"}, {"generator", "auvnet"}}}, {"scene", 0}};
  json accessors = json::array(), primitives = json::array(), materials = json::array();
  json textures = json::array(), images = json::array();
  Binary binary;

  for (size_t k = 0; k < mesh.materials.size(); ++k) {
    // glTF indexes one vertex per distinct (position, uv, normal) corner.
    std::map<std::tuple<int, int, int>, uint32_t> corner_vertex;
    std::vector<float> positions, coordinates, directions;
    std::vector<uint32_t> indices;
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      if ((mesh.FM.size() == mesh.F.rows() ? mesh.FM[f] : 0) != static_cast<int>(k)) continue;
      for (int c = 0; c < 3; ++c) {
        const auto key = std::make_tuple(mesh.F(f, c), uvs ? mesh.FUV(f, c) : -1, normals ? mesh.FN(f, c) : -1);
        auto [it, added] = corner_vertex.emplace(key, static_cast<uint32_t>(positions.size() / 3));
        if (added) {
          for (int d = 0; d < 3; ++d) positions.push_back(static_cast<float>(mesh.V(mesh.F(f, c), d)));
          if (uvs) {
            // glTF puts the texture origin at the top left.
            coordinates.push_back(static_cast<float>(mesh.UV(mesh.FUV(f, c), 0)));
            coordinates.push_back(static_cast<float>(1.0 - mesh.UV(mesh.FUV(f, c), 1)));
          }
          if (normals) {
            const Eigen::Vector3f n = unit_normal(mesh, f, mesh.N.row(mesh.FN(f, c)).transpose());
            directions.insert(directions.end(), {n.x(), n.y(), n.z()});
          }
        }
        indices.push_back(it->second);
      }
    }
    if (indices.empty()) continue;
    const size_t count = positions.size() / 3;
    Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>> p(positions.data(),
                                                                                 static_cast<Eigen::Index>(count), 3);
    json attributes;
    attributes["POSITION"] = accessors.size();
    accessors.push_back({{"bufferView", binary.add(positions.data(), positions.size() * 4, kArrayBuffer)},
                         {"componentType", kFloat}, {"count", count}, {"type", "VEC3"},
                         {"min", {p.col(0).minCoeff(), p.col(1).minCoeff(), p.col(2).minCoeff()}},
                         {"max", {p.col(0).maxCoeff(), p.col(1).maxCoeff(), p.col(2).maxCoeff()}}});
    if (uvs) {
      attributes["TEXCOORD_0"] = accessors.size();
      accessors.push_back({{"bufferView", binary.add(coordinates.data(), coordinates.size() * 4, kArrayBuffer)},
                           {"componentType", kFloat}, {"count", count}, {"type", "VEC2"}});
    }
    if (normals) {
      attributes["NORMAL"] = accessors.size();
      accessors.push_back({{"bufferView", binary.add(directions.data(), directions.size() * 4, kArrayBuffer)},
                           {"componentType", kFloat}, {"count", count}, {"type", "VEC3"}});
    }
    const size_t index_accessor = accessors.size();
    accessors.push_back({{"bufferView", binary.add(indices.data(), indices.size() * 4, kElementArrayBuffer)},
                         {"componentType", kUnsignedInt}, {"count", indices.size()}, {"type", "SCALAR"}});

    const Material& m = mesh.materials[k];
    json pbr = {{"baseColorFactor", {m.diffuse[0], m.diffuse[1], m.diffuse[2], m.diffuse[3]}},
                {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}};
    if (!m.texture.empty() && uvs) {
      const std::vector<unsigned char> png = encode_png_rgba(m.texture);
      images.push_back({{"bufferView", binary.add(png.data(), png.size(), 0)}, {"mimeType", "image/png"}});
      textures.push_back({{"source", images.size() - 1}, {"sampler", 0}});
      pbr["baseColorTexture"] = {{"index", textures.size() - 1}};
    }
    materials.push_back({{"name", m.name.empty() ? "m" + std::to_string(k) : m.name},
                         {"pbrMetallicRoughness", pbr},
                         {"alphaMode", translucent(m) ? "BLEND" : "OPAQUE"},
                         {"doubleSided", true}});
    primitives.push_back({{"attributes", attributes}, {"indices", index_accessor}, {"material", materials.size() - 1}});
  }

  gltf["scenes"] = json::array({{{"nodes", {0}}}});
  gltf["nodes"] = json::array({{{"mesh", 0}, {"name", glb.stem().string()}}});
  gltf["meshes"] = json::array({{{"primitives", primitives}}});
  gltf["materials"] = materials;
  gltf["accessors"] = accessors;
  gltf["bufferViews"] = binary.views;
  if (!images.empty()) {
    gltf["images"] = images;
    gltf["textures"] = textures;
    gltf["samplers"] = json::array({{{"magFilter", kLinear}, {"minFilter", kLinearMipmapLinear},
                                     {"wrapS", kClampToEdge}, {"wrapT", kClampToEdge}}});
  }
  while (binary.bytes.size() % 4) binary.bytes.push_back(0);
  gltf["buffers"] = json::array({{{"byteLength", binary.bytes.size()}}});

  // GLB container: header, JSON chunk (space padded), BIN chunk (zero padded).
  std::string text = gltf.dump();
  while (text.size() % 4) text.push_back(' ');
  auto u32 = [](std::string& out, uint32_t value) { out.append(reinterpret_cast<const char*>(&value), 4); };
  std::string file;
  u32(file, 0x46546C67u);  // "glTF"
  u32(file, 2);
  u32(file, static_cast<uint32_t>(12 + 8 + text.size() + 8 + binary.bytes.size()));
  u32(file, static_cast<uint32_t>(text.size()));
  u32(file, 0x4E4F534Au);  // "JSON"
  file += text;
  u32(file, static_cast<uint32_t>(binary.bytes.size()));
  u32(file, 0x004E4942u);  // "BIN"
  file.append(reinterpret_cast<const char*>(binary.bytes.data()), binary.bytes.size());
  write_text_atomically(glb, file);  // binary-safe: std::string holds bytes
}

std::vector<unsigned char> encode_png_rgba(const cv::Mat& rgba) {
  cv::Mat bgra;
  cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", bgra, png)) throw GeometryError("cannot encode a PNG image");
  return png;
}

void write_png_rgba(const fs::path& file, const cv::Mat& rgba) {
  const std::vector<unsigned char> png = encode_png_rgba(rgba);
  write_text_atomically(file, std::string(png.begin(), png.end()));
}

}  // namespace auvnet::geometry
