#pragma once
// Ground-truth part labels of a shape, read from a small JSON file beside (or for) its mesh:
//   { "part_names": ["body", "glass", ...],
//     "face_labels": [0, 0, 2, ...] }    one label per face of the source OBJ, in file order ("f" lines)
// or
//   { "part_names": [...], "point_labels": [...] }   one label per stored point of the dataset shape
// Labels are indices into part_names; -1 marks an unlabelled face or point (left out of the score).
// The VDrift cars' and the Sweet Home 3D chairs' parts.json are the first form (extra keys are ignored).
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "auvnet/geometry/mesh.h"

namespace auvnet::eval {

struct PartLabels {
  std::vector<std::string> part_names;
  Eigen::VectorXi face_labels;   // per source-OBJ face, or 0 rows
  Eigen::VectorXi point_labels;  // per stored point, or 0 rows
};

// Throws EvalError naming the file and the problem (missing keys, a label out of range).
PartLabels read_part_labels(const std::filesystem::path& file);

// Per face, the centroid of the OBJ file's "f" lines in file order (polygons: the mean of their
// corners), in the file's own coordinates. Throws EvalError naming the file.
Eigen::MatrixXd obj_face_centroids(const std::filesystem::path& obj);

struct FaceLabelMatch {
  Eigen::VectorXi labels;  // #F label of each face of the loaded mesh (-1: no source face matched)
  long matched = 0;        // faces whose centroid found a source face within the tolerance
  double rate() const { return labels.size() ? double(matched) / double(labels.size()) : 0.0; }
};

// Assigns per-source-face labels to a loaded mesh by geometry: an importer may reorder faces
// (Assimp splits an OBJ by material), so each loaded face takes the label of the source face
// whose centroid is nearest its own (k-d tree), when within `tolerance` (source units).
//   source_centroids  #S by 3 (obj_face_centroids), source_labels  #S
//   mesh_in_source     the loaded mesh in the source file's coordinates
FaceLabelMatch match_face_labels(const Eigen::MatrixXd& source_centroids, const Eigen::VectorXi& source_labels,
                                 const geometry::Mesh& mesh_in_source, double tolerance);

}  // namespace auvnet::eval
