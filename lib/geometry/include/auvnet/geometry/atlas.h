#pragma once
// A texture atlas for a triangle mesh: charts of faces that look along one of the six axis
// directions, each projected orthographically along it (no flipped or overlapping triangles),
// packed at one common texel density into a square image with a margin around every chart.
#include <Eigen/Core>

namespace auvnet::geometry {

struct AtlasOptions {
  int size = 1024;          // the atlas is size x size texels
  int margin = 4;           // free texels on each side of every chart (room for the gutter)
  double min_cosine = 0.5;  // a chart takes faces whose normal is within acos(min_cosine) of its axis
};

struct Atlas {
  Eigen::MatrixXd UV;    // #UV by 2 texture coordinates in [0, 1], v = 0 at the bottom row
  Eigen::MatrixXi FUV;   // #F by 3 indices into UV; counter-clockwise in UV where F is seen from outside
  Eigen::VectorXi chart; // #F chart of each face, 0 .. chart_count - 1
  int chart_count = 0;
  double texels_per_unit = 0.0;  // texels per unit length of V, the same on every chart
};

// Charts, projection and packing for the triangles (V, F).
//   V  #V by 3 vertex positions
//   F  #F by 3 triangle indices into V (edge-adjacent faces grow charts)
// Throws GeometryError when options are invalid or the charts cannot be packed.
Atlas make_atlas(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const AtlasOptions& options = {});

}  // namespace auvnet::geometry
