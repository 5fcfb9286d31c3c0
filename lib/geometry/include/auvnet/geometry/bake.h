#pragma once
// Baking a textured mesh's appearance into the atlas of another surface near it (a simplified
// wrap): per texel, the original's colour where the texel's surface point meets the original,
// times a shading term for the geometric detail the new surface lost; holes inpainted, a gutter.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "auvnet/geometry/mesh.h"

namespace auvnet::geometry {

struct BakeOptions {
  int size = 1024;              // the texture is size x size texels (the atlas's size)
  double reach = 0.0;           // how far from the new surface the original is looked for (> 0)
  // Detail shading: RGB *= 1 - detail_strength (1 - |n_original . n_new|), a light along the new
  // surface's smooth (interpolated area-weighted vertex) normal n_new, with n_original the
  // original's shading normal (the file's, else the face's). Where both agree the colour is
  // exact; creases, panel lines and bumps the new surface lost come out darker. 0: plain colour.
  double detail_strength = 1.0;
  int gutter = 3;               // rings of texels grown outwards around every chart
  double inpaint_radius = 2.0;  // of cv::inpaint (Telea), for texels whose search found nothing
  int threads = 0;              // 0: all hardware threads
};

// The texture of (V, F) under (UV, FUV): for each texel centre inside a face (or within one
// texel of it, so bilinear lookups at chart borders read baked texels), its point p and face
// normal n; the original's nearest crossing of the line p + t n, |t| <= reach; else its closest
// point if within reach; else the texel is inpainted from its neighbours. Texels more than
// `gutter` outside every chart are transparent black.
//   original  the textured mesh (any soup)
//   V, F      #V by 3 positions, #F by 3 triangles of the new surface, outward
//   UV, FUV   #UV by 2 texture coordinates in [0, 1] (v = 0 at the bottom), #F by 3 indices;
//             charts must not overlap
//   returns   size x size CV_8UC4 RGBA, row 0 at the top
// Throws GeometryError when reach is not positive or the original has no usable triangle.
cv::Mat bake_texture(const Mesh& original, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                     const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV, const BakeOptions& options);

}  // namespace auvnet::geometry
