#include "auvnet/eval/shape_eval.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numeric>

#include "auvnet/common/random.h"
#include "auvnet/eval/error.h"
#include "auvnet/eval/uv_distortion.h"
#include "auvnet/eval/uv_overlap.h"
#include "auvnet/geometry/dataset.h"
#include "auvnet/geometry/prior.h"
#include "auvnet/geometry/shape_mesh.h"
#include "auvnet/geometry/surface_point.h"

namespace auvnet::eval {

namespace fs = std::filesystem;

namespace {

// `count` distinct indices of 0 .. n-1, seeded (all of them, in order, when count >= n).
std::vector<Eigen::Index> draw_indices(Eigen::Index n, int count, std::uint64_t seed) {
  std::vector<Eigen::Index> all(static_cast<size_t>(n));
  std::iota(all.begin(), all.end(), 0);
  if (count >= n) return all;
  Random random(seed);
  for (size_t k = 0; k < static_cast<size_t>(count); ++k) {  // partial Fisher-Yates
    std::swap(all[k], all[k + random.below(all.size() - k)]);
  }
  all.resize(static_cast<size_t>(count));
  return all;
}

// The loaded mesh's faces labelled from the label file (face or point form).
Eigen::VectorXi label_faces(const PartLabels& labels, const geometry::ShapeRecord& record, const geometry::Mesh& mesh,
                            const fs::path& labels_file, double tolerance, long* matched) {
  if (labels.face_labels.size() == 0) {  // point labels: nothing to match
    *matched = -1;
    return Eigen::VectorXi::Constant(mesh.F.rows(), -1);
  }
  const Eigen::MatrixXd centroids = obj_face_centroids(record.source);
  if (centroids.rows() != labels.face_labels.size()) {
    throw EvalError(labels_file.string() + ": " + std::to_string(labels.face_labels.size()) + " face labels but " +
                    record.source.string() + " has " + std::to_string(centroids.rows()) + " faces");
  }
  // The loaded mesh back in the source file's coordinates.
  geometry::Mesh source = mesh;
  const Eigen::Matrix4d back = record.transform.inverse();
  source.V = ((source.V * back.topLeftCorner<3, 3>().transpose()).rowwise() + back.topRightCorner<3, 1>().transpose())
                 .eval();
  const double diagonal = (centroids.colwise().maxCoeff() - centroids.colwise().minCoeff()).norm();
  const FaceLabelMatch match = match_face_labels(centroids, labels.face_labels, source, tolerance * diagonal);
  *matched = match.matched;
  return match.labels;
}

}  // namespace

ShapeEval evaluate_shape(const texture::SurfaceMapper& mapper, const texture::ChartFrames& frames,
                         const fs::path& shape_file, const fs::path& labels_file, const ShapeEvalOptions& options,
                         bool keep_mesh, const std::function<void(const std::string&)>& warn) {
  const geometry::ShapeRecord record = geometry::read_shape(shape_file);
  const geometry::Mesh mesh = geometry::load_shape_mesh(record, warn);
  const PartLabels labels = read_part_labels(labels_file);
  ShapeEval shape;
  shape.name = record.name;
  shape.part_names = labels.part_names;
  shape.faces = mesh.F.rows();
  const Eigen::VectorXi face_labels =
      label_faces(labels, record, mesh, labels_file, options.match_tolerance, &shape.matched_faces);
  if (labels.point_labels.size() > 0 && labels.point_labels.size() != record.cloud.size()) {
    throw EvalError(labels_file.string() + ": " + std::to_string(labels.point_labels.size()) + " point labels but " +
                    shape_file.string() + " stores " + std::to_string(record.cloud.size()) + " points");
  }
  if (record.prior_targets.uv.rows() != record.cloud.size()) {
    throw EvalError(shape_file.string() + ": no prior targets stored (the prior-only baseline needs them)");
  }

  // The evaluated points: a seeded subset of the stored area-weighted samples.
  const auto picked = draw_indices(record.cloud.size(), options.points, derive_seed(options.seed, record.name));
  const Eigen::Index n = static_cast<Eigen::Index>(picked.size());
  shape.points.resize(n, 3);
  Eigen::MatrixXd normals(n, 3);
  shape.truth.resize(n);
  shape.prior_chart.resize(n);
  shape.prior_uv.resize(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index p = picked[static_cast<size_t>(i)];
    shape.points.row(i) = record.cloud.points.row(p).cast<double>();
    normals.row(i) = record.cloud.normals.row(p).cast<double>();
    const int face = record.cloud.face[p];
    shape.truth[i] = labels.point_labels.size() > 0 ? labels.point_labels[p]
                     : (face >= 0 && face < face_labels.size()) ? face_labels[face] : -1;
    Eigen::Index chart = 0;
    record.prior_targets.masks.row(p).maxCoeff(&chart);
    shape.prior_chart[i] = static_cast<int>(chart);
    shape.prior_uv.row(i) = record.prior_targets.uv.row(p).cast<double>();
  }
  // The stored points name their face in the mesh preprocessing loaded; the labels are only right
  // if that is the mesh loaded here: check that each point lies on (the plane of) its face.
  long off_face = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const int face = record.cloud.face[picked[static_cast<size_t>(i)]];
    if (face < 0 || face >= mesh.F.rows()) {
      ++off_face;
      continue;
    }
    const Eigen::Vector3d a = mesh.V.row(mesh.F(face, 0)), normal = geometry::face_normal(mesh, face);
    const double reach = ((mesh.V.row(mesh.F(face, 1)) - mesh.V.row(mesh.F(face, 0))).norm() +
                          (mesh.V.row(mesh.F(face, 2)) - mesh.V.row(mesh.F(face, 0))).norm());
    const Eigen::Vector3d p = shape.points.row(i).transpose();
    if (std::abs((p - a).dot(normal)) > 1e-4 || (p - a).norm() > reach + 1e-4) ++off_face;
  }
  if (off_face > n / 100) {
    throw EvalError(shape_file.string() + ": " + std::to_string(off_face) + " of " + std::to_string(n) +
                    " stored points do not lie on the face they name in " + record.source.string() +
                    " (the mesh has changed since preprocessing?)");
  }
  // UV quality of the aligned mesh, the one auv-export writes (fold-free charts, or the raw UVs).
  texture::TextureOptions texture_options;
  texture_options.size = options.label_size;
  texture_options.fold_free = options.fold_free;
  texture::AlignedShape aligned = texture::align_shape(mapper, frames, record.voxels, mesh, texture_options);
  const FaceDistortion distortion =
      face_distortion(aligned.mesh.V, aligned.mesh.F, aligned.mesh.UV, aligned.mesh.FUV, aligned.mesh.FM);
  const WeightedSummary area = weighted_summary(distortion.area, distortion.weight);
  const WeightedSummary angle = weighted_summary(distortion.angle, distortion.weight);
  const FlipShare flips = flip_share(distortion);
  // Overlap of the evaluated points read through the mesh's UVs (as the exported charts hold them).
  Eigen::VectorXi point_faces(n);
  for (Eigen::Index i = 0; i < n; ++i) point_faces[i] = record.cloud.face[picked[static_cast<size_t>(i)]];
  const OverlapResult overlap = mesh_overlap(aligned.mesh, shape.points, point_faces, mapper.charts(),
                                             options.overlap_resolution, options.overlap_distance);
  // Where the learned map puts the points: read through the aligned mesh, as the exported files
  // hold it (so the fold-free step's effect on alignment is measured too); a point not on its face
  // (at most 1 %, checked above) takes the UV mapper's own value.
  const texture::PointTexels located = texture::locate_points(aligned.mesh, shape.points, point_faces);
  shape.learned_chart = located.chart;
  shape.learned_tex = located.tex;
  std::vector<Eigen::Index> unlocated;
  for (Eigen::Index i = 0; i < n; ++i)
    if (located.chart[i] < 0) unlocated.push_back(i);
  if (!unlocated.empty()) {
    const texture::SurfaceMaps maps = mapper.map(record.voxels, shape.points(unlocated, Eigen::all), normals(unlocated, Eigen::all));
    const Eigen::VectorXi charts = texture::chart_of(maps.masks);
    for (size_t j = 0; j < unlocated.size(); ++j) {
      const Eigen::Index i = unlocated[j], row = static_cast<Eigen::Index>(j);
      shape.learned_chart[i] = charts[row];
      shape.learned_tex.row(i) = frames.to_texture(charts[row], maps.uv.row(row).transpose()).transpose();
    }
  }
  // By name: nine numbers of the same type in a brace list are one swap away from a wrong report.
  shape.quality.area_mean = area.mean;
  shape.quality.area_p95 = area.p95;
  shape.quality.angle_mean = angle.mean;
  shape.quality.angle_p95 = angle.p95;
  shape.quality.flipped_share = flips.flipped;
  shape.quality.collapsed_share = flips.collapsed;
  shape.quality.overlap = overlap.total;
  shape.quality.overlap_per_chart = overlap.per_chart;
  for (const texture::ChartTexture& chart : aligned.charts) {
    shape.quality.utilisation_per_chart.push_back(double(cv::countNonZero(chart.face >= 0)) / double(chart.face.total()));
  }
  shape.quality.point_share_per_chart.assign(static_cast<size_t>(mapper.charts()), 0.0);
  for (Eigen::Index i = 0; i < n; ++i) shape.quality.point_share_per_chart.at(static_cast<size_t>(shape.learned_chart[i])) += 1.0 / double(n);

  if (keep_mesh) {
    shape.face_labels = face_labels;
    if (labels.point_labels.size() > 0) {
      // Point labels: each face takes the label of the stored points on it (the last one read).
      shape.face_labels = Eigen::VectorXi::Constant(mesh.F.rows(), -1);
      for (Eigen::Index p = 0; p < record.cloud.size(); ++p) {
        const int face = record.cloud.face[p];
        if (face >= 0 && face < mesh.F.rows()) shape.face_labels[face] = labels.point_labels[p];
      }
    }
    // The prior's map of the mesh: its chart rule at each face centre, its UV target at each vertex,
    // with what the rule takes from the whole shape (a chair's seat height) measured on the stored
    // points, as in training: the mesh's face centres alone may find another seat, or none.
    const geometry::Prior& prior = geometry::find_prior(record.prior);
    geometry::PointCloud centres;
    centres.points.resize(mesh.F.rows(), 3);
    centres.normals.resize(mesh.F.rows(), 3);
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      centres.points.row(f) = ((mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2))) / 3.0).cast<float>();
      centres.normals.row(f) = geometry::face_normal(mesh, f).transpose().cast<float>();
    }
    const geometry::PriorTargets at_faces = prior.targets_at(record.cloud, centres, record.name);
    shape.prior_face_chart.resize(mesh.F.rows());
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      Eigen::Index chart = 0;
      at_faces.masks.row(f).maxCoeff(&chart);
      shape.prior_face_chart[f] = static_cast<int>(chart);
    }
    geometry::PointCloud vertices;
    vertices.points = mesh.V.cast<float>();
    vertices.normals = geometry::PointMatrix::Zero(mesh.V.rows(), 3);
    vertices.normals.col(1).setOnes();  // the UV target depends on the position alone
    shape.prior_vertex_uv = prior.targets_at(record.cloud, vertices, record.name).uv.cast<double>();
    shape.aligned = std::move(aligned);
  }
  return shape;
}

}  // namespace auvnet::eval
