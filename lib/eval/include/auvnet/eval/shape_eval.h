#pragma once
// One shape prepared for evaluation: its ground-truth labels on area-weighted surface points, where
// the learned map and the prior put those points, and the UV quality of its aligned (exported) mesh.
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "auvnet/eval/part_labels.h"
#include "auvnet/texture/aligned_shape.h"

namespace auvnet::eval {

struct ShapeEvalOptions {
  int points = 16384;             // drawn (seeded) from the shape's stored area-weighted samples
  std::uint64_t seed = 0;
  int label_size = 512;           // chart image size of the aligned mesh and of the label images
  int overlap_resolution = 128;   // texels per side for the overlap measure
  double overlap_distance = 0.05; // "far apart" in the normalised frame
  double match_tolerance = 1e-5;  // face-centroid match, relative to the source mesh's bounding-box diagonal
  bool fold_free = true;          // the aligned mesh's charts untangled, as auv-export writes them
                                  // (false: the raw learned UVs, as auv-export --raw-uv writes them)
};

struct UvQuality {
  double area_mean = 0, area_p95 = 0, angle_mean = 0, angle_p95 = 0;  // uv_distortion.h, area-weighted
  double flipped_share = 0, collapsed_share = 0;                      // shares of the surface area
  double overlap = 0;  // uv_overlap.h mesh_overlap: the points through the aligned mesh's UVs, all charts
  std::vector<double> overlap_per_chart, utilisation_per_chart;       // utilisation: covered texels / all
  // The share of the evaluated points the learned map puts into each chart: a chart that holds
  // nothing on most shapes has collapsed, whatever its texels show.
  std::vector<double> point_share_per_chart;
};

struct ShapeEval {
  std::string name;
  std::vector<std::string> part_names;
  long faces = 0, matched_faces = 0;  // loaded faces and those that found their source face's label (-1: point labels)
  Eigen::MatrixXd points;             // #P by 3 in the normalised frame
  Eigen::VectorXi truth;              // #P part label (-1: unlabelled)
  Eigen::VectorXi learned_chart, prior_chart;  // #P
  Eigen::MatrixXd learned_tex;        // #P by 2 in the run's chart frames ([0, 1]), read through the aligned mesh
  Eigen::MatrixXd prior_uv;           // #P by 2 the prior's UV target (its frame is fitted later)
  UvQuality quality;
  // Kept for a shape that serves as exemplar: the aligned mesh and the prior's map of the mesh.
  texture::AlignedShape aligned;
  Eigen::VectorXi face_labels;        // #F of the mesh
  Eigen::VectorXi prior_face_chart;   // #F the prior's chart at each face centre
  Eigen::MatrixXd prior_vertex_uv;    // #V by 2 the prior's UV at each vertex
};

// Labels of a shape: `labels_file` read and, for face labels, matched to the loaded mesh's faces.
// `keep_mesh`: keep the aligned mesh and prior map (exemplars). Throws EvalError or the lower
// layers' errors naming the file and the problem.
ShapeEval evaluate_shape(const texture::SurfaceMapper& mapper, const texture::ChartFrames& frames,
                         const std::filesystem::path& shape_file, const std::filesystem::path& labels_file,
                         const ShapeEvalOptions& options, bool keep_mesh,
                         const std::function<void(const std::string&)>& warn);

}  // namespace auvnet::eval
