#include "auvnet/geometry/dataset.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "auvnet/geometry/atomic_file.h"
#include "auvnet/geometry/error.h"
#include "hdf5_file.h"

namespace fs = std::filesystem;

namespace auvnet::geometry {

namespace {

constexpr const char* kShapeFileName = "vertices_normals_colors_voxels.hdf5";

hsize_t rows(Eigen::Index n) { return static_cast<hsize_t>(n); }

void write_record(hdf5::File& file, const ShapeRecord& r) {
  const hsize_t p = rows(r.cloud.size());
  file.write("vertices", r.cloud.points.data(), {p, 3});
  file.write("normals", r.cloud.normals.data(), {p, 3});
  file.write("colors", r.cloud.colors.data(), {p, 4});
  const auto res = static_cast<hsize_t>(r.voxels.resolution);
  file.write("voxel_color", r.voxels.values.data(), {res, res, res, VoxelGrid::kChannels});
  file.write("faces", r.cloud.face.data(), {p});
  file.write("neighbours", r.neighbours.indices.data(), {rows(r.neighbours.indices.rows()),
                                                          rows(r.neighbours.indices.cols())});
  file.write("neighbour_counts", r.neighbours.counts.data(), {rows(r.neighbours.counts.size())});
  // Row-major on disk, like every other array: transform[i][j] is row i, column j.
  const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> transform = r.transform;
  file.write("transform", transform.data(), {4, 4});
  if (!r.prior.empty()) {
    file.write("prior_masks", r.prior_targets.masks.data(),
               {rows(r.prior_targets.masks.rows()), rows(r.prior_targets.masks.cols())});
    file.write("prior_uv", r.prior_targets.uv.data(), {rows(r.prior_targets.uv.rows()), 2});
  }
  file.set_attribute("name", r.name);
  file.set_attribute("source", r.source.string());
  file.set_attribute("material_count", static_cast<long>(r.material_count));
  file.set_attribute("prior", r.prior);
  file.set_attribute("settings", r.settings);
}

// Reads an array of the given rank into a row-major Eigen matrix with `cols` columns.
template <typename Matrix>
Matrix read_matrix(const hdf5::File& file, const std::string& name, Eigen::Index cols, Eigen::Index expected_rows) {
  std::vector<hsize_t> dims;
  using Scalar = typename Matrix::Scalar;
  std::vector<Scalar> values;
  if constexpr (std::is_same_v<Scalar, float>) values = file.read_floats(name, 2, dims);
  else values = file.read_ints(name, 2, dims);
  if ((cols >= 0 && static_cast<Eigen::Index>(dims[1]) != cols) ||
      (expected_rows >= 0 && static_cast<Eigen::Index>(dims[0]) != expected_rows)) {
    throw GeometryError(file.path().string() + ": dataset '" + name + "' has an unexpected shape");
  }
  return Eigen::Map<const Matrix>(values.data(), static_cast<Eigen::Index>(dims[0]), static_cast<Eigen::Index>(dims[1]));
}

Eigen::VectorXi read_vector(const hdf5::File& file, const std::string& name, Eigen::Index expected) {
  std::vector<hsize_t> dims;
  const std::vector<std::int32_t> values = file.read_ints(name, 1, dims);
  if (static_cast<Eigen::Index>(dims[0]) != expected) {
    throw GeometryError(file.path().string() + ": dataset '" + name + "' has an unexpected length");
  }
  return Eigen::Map<const Eigen::VectorXi>(values.data(), expected);
}

ShapeRecord read_record(const hdf5::File& file) {
  ShapeRecord r;
  r.name = file.string_attribute("name");
  r.source = file.string_attribute("source");
  r.material_count = static_cast<int>(file.int_attribute("material_count"));
  r.prior = file.string_attribute("prior");
  r.settings = file.string_attribute("settings");
  r.cloud.points = read_matrix<PointMatrix>(file, "vertices", 3, -1);
  const Eigen::Index p = r.cloud.points.rows();
  r.cloud.normals = read_matrix<PointMatrix>(file, "normals", 3, p);
  r.cloud.colors = read_matrix<ColorMatrix>(file, "colors", 4, p);
  r.cloud.face = read_vector(file, "faces", p);
  std::vector<hsize_t> dims;
  r.voxels.values = file.read_floats("voxel_color", 4, dims);
  if (dims[0] != dims[1] || dims[0] != dims[2] || dims[3] != VoxelGrid::kChannels) {
    throw GeometryError(file.path().string() + ": dataset 'voxel_color' is not [R,R,R,5]");
  }
  r.voxels.resolution = static_cast<int>(dims[0]);
  r.neighbours.indices = read_matrix<IndexMatrix>(file, "neighbours", -1, p);
  r.neighbours.counts = read_vector(file, "neighbour_counts", p);
  const std::vector<double> transform = file.read_doubles("transform", 2, dims);
  if (dims[0] != 4 || dims[1] != 4) throw GeometryError(file.path().string() + ": 'transform' is not 4x4");
  r.transform = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(transform.data());
  if (!r.prior.empty()) {
    r.prior_targets.masks = read_matrix<MaskMatrix>(file, "prior_masks", -1, p);
    r.prior_targets.uv = read_matrix<UvMatrix>(file, "prior_uv", 2, p);
  }
  check_record(file.path(), r);
  return r;
}

}  // namespace

void check_record(const fs::path& file, const ShapeRecord& r) {
  auto fail = [&](const std::string& what) { throw GeometryError(file.string() + ": " + what); };
  // Everything downstream (the fit, the export) would turn one NaN into NaN weights or UVs.
  if (!r.cloud.points.allFinite()) fail("'vertices' holds NaN or infinite values");
  if (!r.cloud.normals.allFinite()) fail("'normals' holds NaN or infinite values");
  if (!r.cloud.colors.allFinite()) fail("'colors' holds NaN or infinite values");
  if (!std::all_of(r.voxels.values.begin(), r.voxels.values.end(), [](float v) { return std::isfinite(v); })) {
    fail("'voxel_color' holds NaN or infinite values");
  }
  if (!r.transform.allFinite()) fail("'transform' holds NaN or infinite values");
  if (!r.prior.empty() && (!r.prior_targets.masks.allFinite() || !r.prior_targets.uv.allFinite())) {
    fail("the prior targets hold NaN or infinite values");
  }
  const Eigen::Index points = r.cloud.points.rows();
  if (r.neighbours.indices.size() > 0 &&
      (r.neighbours.indices.minCoeff() < -1 || r.neighbours.indices.maxCoeff() >= points)) {  // -1 pads a list
    fail("'neighbours' holds point indices outside -1.." + std::to_string(points - 1));
  }
  // The counts are of every neighbour within the radius, also those beyond the stored columns.
  if (r.neighbours.counts.size() > 0 && r.neighbours.counts.minCoeff() < 0) fail("'neighbour_counts' is negative");
}

fs::path shape_file(const fs::path& dataset, const std::string& name) {
  return dataset / "shapes" / name / kShapeFileName;
}

void write_shape(const fs::path& file, const ShapeRecord& record) {
  write_atomically(file, [&](const fs::path& temporary) {
    const std::lock_guard<std::mutex> lock(hdf5::hdf5_lock());
    hdf5::File out = hdf5::File::create(temporary);
    write_record(out, record);
    out.close();
  });
}

ShapeRecord read_shape(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw GeometryError(file.string() + ": no such shape file");
  const std::lock_guard<std::mutex> lock(hdf5::hdf5_lock());
  return read_record(hdf5::File::open(file));
}

std::string read_shape_settings(const fs::path& file) {
  if (!fs::is_regular_file(file)) return {};
  const std::lock_guard<std::mutex> lock(hdf5::hdf5_lock());
  try {
    return hdf5::File::open(file).string_attribute("settings");
  } catch (const GeometryError&) {
    return {};
  }
}

std::vector<ManifestEntry> scan_dataset(const fs::path& dataset) {
  std::vector<ManifestEntry> entries;
  const fs::path shapes = dataset / "shapes";
  if (!fs::is_directory(shapes)) return entries;
  for (const auto& folder : fs::directory_iterator(shapes)) {
    const fs::path file = folder.path() / kShapeFileName;
    if (!fs::is_regular_file(file)) continue;
    const std::lock_guard<std::mutex> lock(hdf5::hdf5_lock());
    const hdf5::File in = hdf5::File::open(file);
    entries.push_back({in.string_attribute("name"), fs::relative(file, dataset),
                       in.string_attribute("source"), static_cast<long>(in.dims("vertices")[0])});
  }
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return entries;
}

void write_manifest(const fs::path& dataset, const std::string& settings) {
  nlohmann::json shapes = nlohmann::json::array();
  for (const ManifestEntry& e : scan_dataset(dataset)) {
    shapes.push_back({{"name", e.name}, {"file", e.file.string()}, {"source", e.source.string()},
                      {"points", e.points}});
  }
  const nlohmann::json manifest = {{"format", "auvnet-dataset"}, {"version", 1},
                                   {"settings", nlohmann::json::parse(settings)}, {"shapes", shapes}};
  write_text_atomically(dataset / "manifest.json", manifest.dump(2) + "\n");
}

std::vector<ManifestEntry> read_manifest(const fs::path& dataset) {
  const fs::path path = dataset / "manifest.json";
  std::ifstream in(path);
  if (!in) throw GeometryError(path.string() + ": no dataset manifest (run auv-preprocess first)");
  try {
    const nlohmann::json manifest = nlohmann::json::parse(in);
    std::vector<ManifestEntry> entries;
    for (const auto& shape : manifest.at("shapes")) {
      entries.push_back({shape.at("name").get<std::string>(), shape.at("file").get<std::string>(),
                         shape.at("source").get<std::string>(), shape.at("points").get<long>()});
    }
    return entries;
  } catch (const nlohmann::json::exception& e) {
    throw GeometryError(path.string() + ": malformed manifest (" + e.what() + ")");
  }
}

}  // namespace auvnet::geometry
