#pragma once
// How far one surface is from another: geometric (approximate Hausdorff) and in colour.
#include <Eigen/Core>
#include <cstdint>

#include "auvnet/geometry/mesh.h"

namespace auvnet::geometry {

// One-sided approximate Hausdorff distance, CGAL's: the largest distance from `samples` random
// points on (A_V, A_F) (area-uniform) to the surface (B_V, B_F). Either may be any triangle soup.
//   A_V, B_V  #A_V by 3, #B_V by 3 vertex positions
//   A_F, B_F  #A_F by 3, #B_F by 3 triangle indices
double hausdorff_distance(const Eigen::MatrixXd& A_V, const Eigen::MatrixXi& A_F, const Eigen::MatrixXd& B_V,
                          const Eigen::MatrixXi& B_F, int samples, std::uint64_t seed);

// Colour difference of two textured surfaces at corresponding points: `samples` area-uniform
// points of `reference`, each against the colour of `other` at its closest point. Points farther
// than `max_distance` from `other` have no counterpart there (hidden layers, detail bridged by a
// wrap): they count in `all` only.
struct ColorError {
  Eigen::Vector4d matched = Eigen::Vector4d::Zero();  // mean |difference| per channel R, G, B, A
                                                      // (0..255) over points within max_distance
  Eigen::Vector4d all = Eigen::Vector4d::Zero();      // the same over every point
  double matched_fraction = 0.0;
  double mean() const { return matched.mean(); }      // over the four channels
};
ColorError color_error(const Mesh& reference, const Mesh& other, int samples, std::uint64_t seed,
                       double max_distance);

}  // namespace auvnet::geometry
