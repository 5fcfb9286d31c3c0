#include "auvnet/texture/aligned_shape.h"

#include <algorithm>
#include <thread>

#include "auvnet/common/threads.h"
#include "auvnet/geometry/surface_point.h"
#include "auvnet/texture/seams.h"

namespace auvnet::texture {

PointTexels locate_points(const geometry::Mesh& aligned, const Eigen::MatrixXd& points, const Eigen::VectorXi& face) {
  PointTexels located;
  located.chart = Eigen::VectorXi::Constant(points.rows(), -1);
  located.tex = Eigen::MatrixXd::Zero(points.rows(), 2);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const int f = face[i];
    if (f < 0 || f >= aligned.F.rows()) continue;
    const Eigen::Vector3d b = geometry::barycentric(aligned, f, points.row(i).transpose());
    Eigen::Vector2d uv = Eigen::Vector2d::Zero();
    for (int c = 0; c < 3; ++c) uv += b[c] * aligned.UV.row(aligned.FUV(f, c)).transpose();
    located.tex.row(i) = uv.transpose();
    located.chart[i] = aligned.FM[f];
  }
  return located;
}

std::string chart_image_name(int chart) { return "chart-" + std::to_string(chart) + ".png"; }

AlignedUvs align_uvs(const SurfaceMapper& mapper, const ChartFrames& frames, const Eigen::VectorXf& code,
                     const geometry::Mesh& mesh, const TextureOptions& options) {
  // The masker decides each face by its centre and normal (as the reference does).
  const Eigen::Index faces = mesh.F.rows();
  Eigen::MatrixXd centres(faces, 3), normals(faces, 3);
  const Eigen::Vector3d middle = Eigen::Vector3d::Constant(1.0 / 3.0);
  for (Eigen::Index f = 0; f < faces; ++f) {
    centres.row(f) = (mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2))) / 3.0;
    normals.row(f) = geometry::surface_normal(mesh, f, middle, geometry::face_normal(mesh, f)).transpose();
  }
  AlignedUvs aligned;
  aligned.face_chart = chart_of(mapper.map(code, centres, normals, Wanted::masks).masks);
  const Eigen::MatrixXd vertex_uv = mapper.map(code, mesh.V, mesh.V, Wanted::uv).uv;
  ChartUvs uvs = split_seams(mesh.F, aligned.face_chart, vertex_uv, frames);
  if (options.fold_free) {
    const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    uvs = fold_free_charts(mesh.V, mesh.F, uvs.UV, uvs.FUV, aligned.face_chart, frames.charts(), options.untangle,
                           threads, &aligned.fold_free);
  }
  aligned.UV = std::move(uvs.UV);
  aligned.FUV = std::move(uvs.FUV);
  return aligned;
}

AlignedShape textured_shape(const geometry::Mesh& mesh, AlignedUvs uvs, std::vector<ChartTexture> charts) {
  AlignedShape shape;
  shape.charts = std::move(charts);
  shape.fold_free = std::move(uvs.fold_free);
  geometry::Mesh& out = shape.mesh;
  out.V = mesh.V;
  out.F = mesh.F;
  out.N = mesh.N;
  out.FN = mesh.FN;
  out.UV = std::move(uvs.UV);
  out.FUV = std::move(uvs.FUV);
  out.FM = std::move(uvs.face_chart);
  for (size_t k = 0; k < shape.charts.size(); ++k) {
    geometry::Material material;
    material.name = "chart" + std::to_string(k);
    material.texture = shape.charts[k].rgba;
    material.texture_path = chart_image_name(static_cast<int>(k));
    out.materials.push_back(material);
  }
  return shape;
}

AlignedShape align_shape(const SurfaceMapper& mapper, const ChartFrames& frames, const geometry::VoxelGrid& voxels,
                         const geometry::Mesh& mesh, const TextureOptions& options) {
  AlignedUvs uvs = align_uvs(mapper, frames, mapper.code(voxels), mesh, options);
  std::vector<ChartTexture> charts(frames.charts());
  run_on_threads(frames.charts(),
                 [&](int k) { charts[k] = chart_texture(mesh, uvs.UV, uvs.FUV, uvs.face_chart, k, options); });
  return textured_shape(mesh, std::move(uvs), std::move(charts));
}

}  // namespace auvnet::texture
