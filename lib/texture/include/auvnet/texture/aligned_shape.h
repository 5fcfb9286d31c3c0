#pragma once
// One shape with the run's aligned UVs and textures: each face in the chart the masker gives its
// centre, each vertex at the UV mapper's coordinate (split along chart seams), each chart then
// untangled so that no UV triangle folds over (fold_free.h; TextureOptions::fold_free), one texture
// image per chart resampled from the shape's own texture.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "auvnet/geometry/mesh.h"
#include "auvnet/geometry/voxelize.h"
#include "auvnet/texture/chart_frames.h"
#include "auvnet/texture/chart_texture.h"
#include "auvnet/texture/fold_free.h"
#include "auvnet/texture/surface_mapper.h"

namespace auvnet::texture {

struct AlignedShape {
  // The original's positions, faces (all of them, in order) and normals; UV and FUV in the charts'
  // images; FM = the chart of each face; one material per chart whose texture is the chart's image
  // (texture_path "chart-K.png").
  geometry::Mesh mesh;
  std::vector<ChartTexture> charts;  // the same images, with the face behind each texel
  FoldFreeReport fold_free;          // the untangling per chart (empty when options.fold_free is off)
};

// `mesh` is the shape in the dataset's normalised frame (geometry/shape_mesh.h), `voxels` its
// grid from the dataset (the encoder's input).
AlignedShape align_shape(const SurfaceMapper& mapper, const ChartFrames& frames, const geometry::VoxelGrid& voxels,
                         const geometry::Mesh& mesh, const TextureOptions& options);

// The UV half of align_shape, for the shape with shape code `code` (SurfaceMapper::code, or one
// predicted from an image): the chart of each face, the UVs split along chart seams in the
// charts' images and, with options.fold_free, untangled.
struct AlignedUvs {
  Eigen::MatrixXd UV;
  Eigen::MatrixXi FUV;
  Eigen::VectorXi face_chart;
  FoldFreeReport fold_free;
};
AlignedUvs align_uvs(const SurfaceMapper& mapper, const ChartFrames& frames, const Eigen::VectorXf& code,
                     const geometry::Mesh& mesh, const TextureOptions& options);

// `mesh` with `uvs` and one material per chart showing charts[K].rgba: align_shape's result for
// chart images made elsewhere (charts[K].face may then be empty).
AlignedShape textured_shape(const geometry::Mesh& mesh, AlignedUvs uvs, std::vector<ChartTexture> charts);

// Where points on an aligned mesh land in its chart images: each point's chart (its face's) and
// texture coordinate (its face's UVs at the point's barycentric coordinates).
//   aligned  a mesh with UV, FUV and FM (align_shape's)
//   points   #P by 3 on the mesh, face #P the face each lies on (-1 or out of range: not located)
struct PointTexels {
  Eigen::VectorXi chart;  // #P chart, -1 where the point was not located
  Eigen::MatrixXd tex;    // #P by 2 texture coordinates in [0, 1] (0 where not located)
};
PointTexels locate_points(const geometry::Mesh& aligned, const Eigen::MatrixXd& points, const Eigen::VectorXi& face);

// "chart-K.png": the file name of chart K's image beside an exported mesh.
std::string chart_image_name(int chart);

}  // namespace auvnet::texture
