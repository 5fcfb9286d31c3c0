#pragma once
// How faithfully exported textures reproduce the original: colours read through the exported UVs
// and chart images at random surface points, against the original mesh's colours there.
#include <Eigen/Core>
#include <cstdint>

#include "auvnet/geometry/mesh.h"
#include "auvnet/texture/aligned_shape.h"

namespace auvnet::texture {

struct RoundTripError {
  long points = 0;
  // Mean absolute difference per channel (R, G, B, A) in 0..255 ...
  Eigen::Vector4d all = Eigen::Vector4d::Zero();      // ... over all points
  Eigen::Vector4d covered = Eigen::Vector4d::Zero();  // ... over points whose texel some face covers
  Eigen::Vector4d own = Eigen::Vector4d::Zero();      // ... over points whose texel their own face covers
  double covered_share = 0, own_share = 0;           // of the points
};

// `samples` area-uniform points of `original` (seeded), each read bilinearly from its face's chart
// image at the UV interpolated from shape.mesh (same faces as `original`). A point's texel is the
// one its UV falls in; "covered" texels were rasterised, the others filled by gutter or inpainting;
// "own" excludes points hidden under another face where charts overlap.
RoundTripError round_trip_error(const geometry::Mesh& original, const AlignedShape& shape, int samples,
                                std::uint64_t seed);

}  // namespace auvnet::texture
