// Writes the fuzzers' seed corpora, made from the sample data (data/samples), into OUT/NAME/:
// a sample car cut down to a few faces with 8x8 textures (so a seed is a few KB and libFuzzer's
// mutations reach every part of it), written as OBJ + MTL by our writer and by Assimp's
// exporters in the other formats, as GLB and glTF, its texture in several image formats, a
// dataset shape file and manifest sampled from it, and its part labels.
// Usage: fuzz_make_seeds SAMPLES_DIR OUT_DIR. Everything is deterministic (fixed seeds).
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/export.h"
#include "auvnet/geometry/import.h"
#include "auvnet/geometry/neighbours.h"
#include "auvnet/geometry/sample.h"
#include "auvnet/geometry/voxelize.h"

namespace fs = std::filesystem;
using namespace auvnet::geometry;

namespace {

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw GeometryError(file.string() + ": cannot read");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << bytes;
  if (!out.flush()) throw GeometryError(file.string() + ": cannot write");
}

// The first `per_material` faces of each material, with only the vertices, UVs and normals they
// use; textures shrunk to 8x8 and all named texture.png (the file fuzz_obj provides).
Mesh cut_down(const Mesh& mesh, int per_material) {
  Mesh out;
  out.materials = mesh.materials;
  for (Material& m : out.materials) {
    if (m.texture.empty()) continue;
    cv::resize(m.texture, m.texture, cv::Size(8, 8), 0, 0, cv::INTER_AREA);
    m.texture_path = "texture.png";
  }
  std::vector<Eigen::Index> kept;
  std::map<int, int> taken;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    if (taken[mesh.FM[f]]++ < per_material) kept.push_back(f);
  }
  // Renumbers the rows of `rows` that `faces` use, in order of first use.
  auto compact = [&](const Eigen::MatrixXi& faces, const Eigen::MatrixXd& rows, Eigen::MatrixXi& new_faces,
                     Eigen::MatrixXd& new_rows) {
    if (faces.rows() == 0) return;
    std::map<int, int> index;
    std::vector<int> order;
    new_faces.resize(static_cast<Eigen::Index>(kept.size()), 3);
    for (size_t i = 0; i < kept.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        const auto [it, added] = index.emplace(faces(kept[i], k), static_cast<int>(order.size()));
        if (added) order.push_back(faces(kept[i], k));
        new_faces(static_cast<Eigen::Index>(i), k) = it->second;
      }
    }
    new_rows.resize(static_cast<Eigen::Index>(order.size()), rows.cols());
    for (size_t i = 0; i < order.size(); ++i) new_rows.row(static_cast<Eigen::Index>(i)) = rows.row(order[i]);
  };
  compact(mesh.F, mesh.V, out.F, out.V);
  compact(mesh.FUV, mesh.UV, out.FUV, out.UV);
  compact(mesh.FN, mesh.N, out.FN, out.N);
  out.FM.resize(static_cast<Eigen::Index>(kept.size()));
  for (size_t i = 0; i < kept.size(); ++i) out.FM[static_cast<Eigen::Index>(i)] = mesh.FM[kept[i]];
  return out;
}

// Assimp's exporters on the cut-down OBJ: the other formats Assimp reads back.
void export_with_assimp(const fs::path& obj, const fs::path& work, const fs::path& out) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(obj.string(), 0);
  if (scene == nullptr) throw GeometryError(obj.string() + ": " + importer.GetErrorString());
  Assimp::Exporter exporter;
  // (Assimp's format id, the fuzzer and file it seeds; fuzz_assimp's first byte picks the
  // extension: its index in that fuzzer's list.)
  struct Target {
    const char* format;
    fs::path seed;
    int selector;  // -1: no selector byte
  };
  const Target targets[] = {
      {"ply", "ply/car-ascii.ply", -1},    {"plyb", "ply/car-binary.ply", -1},  {"glb2", "gltf/car-assimp.glb", -1},
      {"stl", "assimp/car-ascii.stl", 1},  {"stlb", "assimp/car-binary.stl", 1}, {"collada", "assimp/car.dae", 2},
      {"fbx", "assimp/car-binary.fbx", 3}, {"fbxa", "assimp/car-ascii.fbx", 3},  {"3ds", "assimp/car.3ds", 5},
      {"x3d", "assimp/car.x3d", 6},
  };
  for (const Target& t : targets) {
    const fs::path file = work / ("export" + t.seed.extension().string());
    if (exporter.Export(scene, t.format, file.string()) != AI_SUCCESS) {
      std::fprintf(stderr, "make_seeds: Assimp cannot export '%s': %s\n", t.format, exporter.GetErrorString());
      continue;
    }
    std::string bytes = read_file(file);
    if (t.selector >= 0) bytes.insert(bytes.begin(), static_cast<char>(t.selector));
    write_file(out / t.seed, bytes);
  }
}

// The GLB's JSON with its binary chunk moved into a data: URI: a glTF that is one file.
std::string gltf_with_data_uri(const std::string& glb) {
  auto u32 = [&](size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(glb.at(at + static_cast<size_t>(i)));
    return v;
  };
  const std::uint32_t json_length = u32(12);
  nlohmann::json document = nlohmann::json::parse(glb.substr(20, json_length));
  const size_t bin = 20 + json_length;
  const std::string data = glb.substr(bin + 8, u32(bin));
  static const char* const alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string base64;
  auto byte = [&](size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(data[i])); };
  for (size_t i = 0; i < data.size(); i += 3) {
    const size_t left = data.size() - i;
    const std::uint32_t n = byte(i) << 16 | (left > 1 ? byte(i + 1) << 8 : 0) | (left > 2 ? byte(i + 2) : 0);
    base64 += alphabet[n >> 18 & 63];
    base64 += alphabet[n >> 12 & 63];
    base64 += left > 1 ? alphabet[n >> 6 & 63] : '=';
    base64 += left > 2 ? alphabet[n & 63] : '=';
  }
  document["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64;
  return document.dump();
}

ShapeRecord shape_of(const Mesh& mesh, bool with_prior) {
  ShapeRecord r;
  r.name = "car";
  r.source = "cars/ATT/model.obj";
  r.material_count = static_cast<int>(mesh.materials.size());
  r.cloud = sample_surface(mesh, 32, 7);
  r.voxels = voxelize(r.cloud, 4);
  r.neighbours = find_neighbours(r.cloud.points, 0.5f, 4, 7);
  r.settings = R"({"points":32,"voxels":4})";
  if (with_prior) {
    // Two charts split by the sign of x, UV from (y, z): the shape of a prior's targets.
    r.prior = "shapenet-cars";
    const Eigen::Index p = r.cloud.size();
    r.prior_targets.masks = MaskMatrix::Zero(p, 2);
    r.prior_targets.uv.resize(p, 2);
    for (Eigen::Index i = 0; i < p; ++i) {
      r.prior_targets.masks(i, r.cloud.points(i, 0) < 0 ? 0 : 1) = 1;
      r.prior_targets.uv.row(i) << r.cloud.points(i, 1), r.cloud.points(i, 2);
    }
  }
  return r;
}

void write_images(const Mesh& mesh, const fs::path& out) {
  cv::Mat rgba;
  for (const Material& m : mesh.materials) {
    if (!m.texture.empty()) rgba = m.texture;
  }
  cv::Mat bgra, bgr, grey, wide;
  cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  cv::cvtColor(rgba, grey, cv::COLOR_RGBA2GRAY);
  bgr.convertTo(wide, CV_16U, 257.0);
  const std::pair<const char*, const cv::Mat*> images[] = {
      {"rgba.png", &bgra}, {"rgb.png", &bgr}, {"grey.png", &grey}, {"rgb16.png", &wide},
      {"rgb.jpg", &bgr},   {"rgb.bmp", &bgr}, {"grey.pgm", &grey}, {"rgb16.tif", &wide}};
  for (const auto& [name, image] : images) {
    std::vector<unsigned char> bytes;
    if (!cv::imencode(fs::path(name).extension().string(), *image, bytes)) {
      std::fprintf(stderr, "make_seeds: OpenCV cannot encode %s\n", name);
      continue;
    }
    write_file(out / "texture" / name, std::string(bytes.begin(), bytes.end()));
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s SAMPLES_DIR OUT_DIR\n", argv[0]);
    return 2;
  }
  const fs::path samples = argv[1], out = argv[2], work = out / "work";
  try {
    fs::remove_all(out);
    fs::create_directories(work);
    const fs::path car_dir = samples / "cars" / "ATT";
    const Mesh car = cut_down(load_mesh(car_dir / "model.obj"), 12);
    // OBJ + MTL: our writer's files, joined as fuzz_obj reads them.
    write_obj(work / "model.obj", car);
    const std::string obj = read_file(work / "model.obj");
    write_file(out / "obj" / "car", obj + "\n#--- model.mtl\n" + read_file(work / "model.mtl"));
    ImportOptions spot_options;
    spot_options.texture_override = samples / "spot" / "spot_texture.png";
    const Mesh spot = cut_down(load_mesh(samples / "spot" / "spot_triangulated.obj", spot_options), 24);
    write_obj(work / "spot.obj", spot);
    write_file(out / "obj" / "spot-without-mtl", read_file(work / "spot.obj"));
    export_with_assimp(work / "model.obj", work, out);
    write_glb(work / "model.glb", car);
    const std::string glb = read_file(work / "model.glb");
    write_file(out / "gltf" / "car.glb", glb);
    write_file(out / "gltf" / "car.gltf", gltf_with_data_uri(glb));
    write_images(car, out);
    // The dataset store: a shape file without and with prior targets, and a manifest.
    const fs::path dataset = work / "dataset";
    write_shape(shape_file(dataset, "car"), shape_of(car, true));
    write_file(out / "shape" / "car-prior.hdf5", read_file(shape_file(dataset, "car")));
    write_shape(shape_file(dataset, "car"), shape_of(car, false));
    write_file(out / "shape" / "car.hdf5", read_file(shape_file(dataset, "car")));
    write_manifest(dataset, R"({"points":32})");
    write_file(out / "manifest" / "manifest.json", read_file(dataset / "manifest.json"));
    // Part labels: the car's own file with as many face labels as the cut-down car has faces,
    // the point form, and (first byte '1') the OBJ the face labels refer to.
    nlohmann::json parts = nlohmann::json::parse(read_file(car_dir / "parts.json"));
    auto& faces = parts["face_labels"];
    faces.erase(faces.begin() + std::min<std::ptrdiff_t>(faces.size(), car.F.rows()), faces.end());
    write_file(out / "part_labels" / "faces", "0" + parts.dump());
    nlohmann::json points = {{"part_names", parts["part_names"]}, {"point_labels", {0, 1, 2, -1, 1, 0}}};
    write_file(out / "part_labels" / "points", "0" + points.dump());
    write_file(out / "part_labels" / "obj", "1" + obj);
    fs::remove_all(work);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
