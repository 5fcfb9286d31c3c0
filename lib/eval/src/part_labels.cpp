#include "auvnet/eval/part_labels.h"

#include <charconv>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "auvnet/eval/error.h"
#include "nearest.h"

namespace auvnet::eval {

namespace fs = std::filesystem;

namespace {

Eigen::VectorXi read_label_list(const nlohmann::json& list, int parts, const fs::path& file, const char* key) {
  if (!list.is_array()) throw EvalError(file.string() + ": '" + key + "' is not a list");
  Eigen::VectorXi labels(static_cast<Eigen::Index>(list.size()));
  for (size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& item = list[i];
    if (!item.is_number_integer()) throw EvalError(file.string() + ": " + key + "[" + std::to_string(i) + "] is not an integer");
    // Compared at the JSON's own width: get<int>() would wrap 4294967296 to the valid label 0.
    const bool in_range = item.is_number_unsigned() ? item.get<std::uint64_t>() < static_cast<std::uint64_t>(parts)
                                                    : item.get<std::int64_t>() >= -1 && item.get<std::int64_t>() < parts;
    if (!in_range) {
      throw EvalError(file.string() + ": " + key + "[" + std::to_string(i) + "] = " + item.dump() +
                      " is not -1 or an index into part_names (" + std::to_string(parts) + " parts)");
    }
    labels[static_cast<Eigen::Index>(i)] = static_cast<int>(item.get<std::int64_t>());
  }
  return labels;
}

}  // namespace

PartLabels read_part_labels(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw EvalError(file.string() + ": cannot open the label file");
  nlohmann::json json;
  try {
    in >> json;
  } catch (const nlohmann::json::exception& e) {
    throw EvalError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!json.is_object() || !json.contains("part_names") || !json["part_names"].is_array()) {
    throw EvalError(file.string() + ": needs a 'part_names' list");
  }
  PartLabels labels;
  for (const auto& name : json["part_names"]) {
    if (!name.is_string()) throw EvalError(file.string() + ": 'part_names' holds a non-string");
    labels.part_names.push_back(name.get<std::string>());
  }
  const int parts = static_cast<int>(labels.part_names.size());
  if (json.contains("face_labels")) labels.face_labels = read_label_list(json["face_labels"], parts, file, "face_labels");
  if (json.contains("point_labels")) labels.point_labels = read_label_list(json["point_labels"], parts, file, "point_labels");
  if (labels.face_labels.size() == 0 && labels.point_labels.size() == 0) {
    throw EvalError(file.string() + ": needs 'face_labels' or 'point_labels'");
  }
  return labels;
}

Eigen::MatrixXd obj_face_centroids(const fs::path& obj) {
  std::ifstream in(obj);
  if (!in) throw EvalError(obj.string() + ": cannot open the mesh file");
  std::vector<Eigen::Vector3d> vertices, centroids;
  std::string line;
  long line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream words(line);
    std::string kind;
    words >> kind;
    if (kind == "v") {
      Eigen::Vector3d v;
      if (!(words >> v.x() >> v.y() >> v.z())) throw EvalError(obj.string() + ":" + std::to_string(line_number) + ": bad vertex");
      vertices.push_back(v);
    } else if (kind == "f") {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int corners = 0;
      std::string corner;
      while (words >> corner) {
        // "v", "v/vt", "v//vn", "v/vt/vn"; negative indices count back from the latest vertex.
        const std::string digits = corner.substr(0, corner.find('/'));
        long index = 0;
        const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
        if (error != std::errc() || end != digits.data() + digits.size()) {
          throw EvalError(obj.string() + ":" + std::to_string(line_number) + ": face corner '" + corner +
                          "' does not start with a vertex index");
        }
        const long resolved = index < 0 ? static_cast<long>(vertices.size()) + index : index - 1;
        if (resolved < 0 || resolved >= static_cast<long>(vertices.size())) {
          throw EvalError(obj.string() + ":" + std::to_string(line_number) + ": face corner '" + corner +
                          "' names no vertex read so far");
        }
        sum += vertices[static_cast<size_t>(resolved)];
        ++corners;
      }
      if (corners < 3) throw EvalError(obj.string() + ":" + std::to_string(line_number) + ": a face needs 3 corners");
      centroids.push_back(sum / corners);
    }
  }
  Eigen::MatrixXd result(static_cast<Eigen::Index>(centroids.size()), 3);
  for (size_t i = 0; i < centroids.size(); ++i) result.row(static_cast<Eigen::Index>(i)) = centroids[i].transpose();
  return result;
}

FaceLabelMatch match_face_labels(const Eigen::MatrixXd& source_centroids, const Eigen::VectorXi& source_labels,
                                 const geometry::Mesh& mesh_in_source, double tolerance) {
  if (source_centroids.rows() != source_labels.size()) {
    throw EvalError("label matching: " + std::to_string(source_labels.size()) + " labels for " +
                    std::to_string(source_centroids.rows()) + " source faces");
  }
  const NearestPoints tree(source_centroids);
  FaceLabelMatch match;
  match.labels = Eigen::VectorXi::Constant(mesh_in_source.F.rows(), -1);
  for (Eigen::Index f = 0; f < mesh_in_source.F.rows(); ++f) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) centroid += mesh_in_source.V.row(mesh_in_source.F(f, k)).transpose() / 3.0;
    double squared = 0;
    const Eigen::Index nearest = tree.nearest(centroid, &squared);
    if (squared <= tolerance * tolerance) {
      match.labels[f] = source_labels[nearest];
      ++match.matched;
    }
  }
  return match;
}

}  // namespace auvnet::eval
