#pragma once
// Orthographic views of coloured points in the normalised frame (x front, y up, z side), for
// looking at where carried labels go wrong. For eyes, not for measurements.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace auvnet::eval {

// Which way a view looks: top from +y (x to the right, +z down), side from +z (x to the right,
// y up), front from +x (-z to the right, y up).
enum class View { top, side, front };

// A width x height CV_8UC3 BGR image (white background) of the points seen along `view`: each
// point a square splat of side 2 radius + 1 pixels in its colour, darkened with depth, the nearer
// point in front. The points' projected bounding box is fitted into the image (same scale on both
// axes, a few pixels of margin).
//   points   #P by 3
//   colours  #P BGR colours
// Throws EvalError on mismatched sizes.
cv::Mat point_view(const Eigen::MatrixXd& points, const std::vector<cv::Vec3b>& colours, View view, int width,
                   int height, int radius = 1);

// A part label's colour (BGR): -1 light grey, then grey, blue, orange, green, purple, repeating.
// The same colours as the exemplars' label images.
cv::Vec3b part_colour(int label);

// Each point's colour by whether `predicted` matches `truth`: green right, red wrong, light grey
// where the truth is unknown (-1).
//   truth, predicted  #P labels
std::vector<cv::Vec3b> correctness_colours(const Eigen::VectorXi& truth, const Eigen::VectorXi& predicted);

}  // namespace auvnet::eval
