#include "auvnet/geometry/simplify_and_bake.h"

#include "auvnet/common/stopwatch.h"
#include "auvnet/geometry/atlas.h"
#include "auvnet/geometry/bake.h"
#include "auvnet/geometry/error.h"
#include "auvnet/geometry/simplify.h"
#include "auvnet/geometry/wrap.h"

namespace auvnet::geometry {

SimplifyResult simplify_and_bake(const Mesh& input, const SimplifyOptions& options, const std::string& what) {
  check_mesh(input, what);
  if (!(options.relative_alpha > 0.0) || !(options.relative_offset > 0.0) || !(options.relative_reach > 0.0)) {
    throw GeometryError(what + ": the relative alpha, offset and reach must be positive");
  }
  if (options.target_faces < 4) throw GeometryError(what + ": the face budget must be at least 4");
  if (options.gutter > options.chart_margin) throw GeometryError(what + ": the gutter must fit in the chart margin");
  const double diagonal = bounding_box_diagonal(input.V);
  SimplifyResult result;
  Stopwatch clock;

  Eigen::MatrixXd W_V;
  Eigen::MatrixXi W_F;
  alpha_wrap(input.V, input.F, diagonal / options.relative_alpha, diagonal / options.relative_offset, W_V, W_F);
  result.wrap_faces = static_cast<int>(W_F.rows());
  result.times.wrap = clock.lap();

  Mesh& mesh = result.mesh;
  simplify(W_V, W_F, options.target_faces, mesh.V, mesh.F);
  result.times.simplify = clock.lap();

  AtlasOptions atlas_options;
  atlas_options.size = options.texture_size;
  atlas_options.margin = options.chart_margin;
  Atlas atlas = make_atlas(mesh.V, mesh.F, atlas_options);
  mesh.UV = std::move(atlas.UV);
  mesh.FUV = std::move(atlas.FUV);
  result.charts = atlas.chart_count;
  result.times.atlas = clock.lap();

  BakeOptions bake;
  bake.size = options.texture_size;
  bake.reach = diagonal / options.relative_reach;
  bake.detail_strength = options.detail_strength;
  bake.gutter = options.gutter;
  bake.threads = options.threads;
  Material material;
  material.name = "baked";
  material.texture = bake_texture(input, mesh.V, mesh.F, mesh.UV, mesh.FUV, bake);
  mesh.materials = {material};
  mesh.FM = Eigen::VectorXi::Zero(mesh.F.rows());
  result.times.bake = clock.lap();
  return result;
}

}  // namespace auvnet::geometry
