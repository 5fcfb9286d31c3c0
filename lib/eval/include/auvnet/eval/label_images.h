#pragma once
// One-shot label transfer through aligned charts: an exemplar's labels written into per-chart
// label images (faces rasterised into UV space, as chart textures are), and read back at any
// other shape's chart and texture coordinate.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace auvnet::eval {

struct LabelImages {
  std::vector<cv::Mat> images;  // per chart, size x size CV_32S labels, row 0 at the top (v = 1)

  // The label at texture coordinate `tex` ([0, 1]^2, v = 0 at the bottom) of `chart` (nearest
  // texel; coordinates outside are clamped); -1 for a chart with no labelled texel.
  int at(int chart, const Eigen::Vector2d& tex) const;
};

// Rasterises each chart's faces (rasterize_uv) and gives every texel the label of the face it
// shows; where faces overlap the one farther from the origin wins (as chart_texture does). Texels
// no face covers take the label of the nearest covered texel of the same chart, so every lookup
// of another shape's point reads a label.
//   V, F        #V by 3, #F by 3 the mesh in the normalised frame (for the overlap priority)
//   UV, FUV     texture coordinates in [0, 1] and their per-face indices
//   face_chart  #F chart of each face, face_labels #F label (-1: unlabelled, never written)
LabelImages rasterise_labels(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& UV,
                             const Eigen::MatrixXi& FUV, const Eigen::VectorXi& face_chart,
                             const Eigen::VectorXi& face_labels, int charts, int size);

}  // namespace auvnet::eval
