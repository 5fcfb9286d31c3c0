#pragma once
// Rasterising triangles in texture space: which surface point each texel of a texture shows.
#include <Eigen/Core>
#include <vector>

namespace auvnet::geometry {

// What one texel shows: a face and barycentric coordinates on it, and how far (in texels) the
// texel's centre lies outside that face (0 inside).
struct TexelSource {
  int face = -1;  // -1: no face within one texel
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();
  double outside = INFINITY;
};

// Rasterises faces into a size x size texture: a texel takes a face it lies in, or else the
// nearest face within one texel (so bilinear lookups at a chart's border read its own colours).
//   UV, FUV   #UV by 2 coordinates (v = 0 at the bottom of the image), #F by 3 indices into UV
//   faces     the faces to rasterise (indices into FUV)
//   priority  empty, or #F list: where faces overlap inside, the highest priority wins (else the
//             first face listed)
//   returns   size * size sources, row-major, row 0 at the top of the image
std::vector<TexelSource> rasterize_uv(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV,
                                      const std::vector<int>& faces, int size,
                                      const Eigen::VectorXd& priority = Eigen::VectorXd());

// All faces 0 .. count-1, for rasterize_uv.
std::vector<int> all_faces(Eigen::Index count);

}  // namespace auvnet::geometry
