#pragma once
// Cutting a mesh along its chart boundaries: a vertex used by faces of several charts gets one
// texture coordinate per chart, so every face indexes its own chart's image and none stretches
// across two.
#include <Eigen/Core>

#include "auvnet/texture/chart_frames.h"

namespace auvnet::texture {

struct ChartUvs {
  Eigen::MatrixXd UV;   // #UV by 2 texture coordinates in [0, 1] of the face's chart image
  Eigen::MatrixXi FUV;  // #F by 3 indices into UV
};

// Texture coordinates for every face corner.
//   F           #F by 3 triangles
//   face_chart  #F chart of each face
//   vertex_uv   #V by 2 UV mapper output at each vertex
//   frames      the run's chart frames (which UV box each chart image covers)
//   returns     one UV row per (vertex, chart) pair that some face uses; faces are kept as they are
ChartUvs split_seams(const Eigen::MatrixXi& F, const Eigen::VectorXi& face_chart, const Eigen::MatrixXd& vertex_uv,
                     const ChartFrames& frames);

}  // namespace auvnet::texture
