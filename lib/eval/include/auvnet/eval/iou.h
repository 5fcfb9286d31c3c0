#pragma once
// Part segmentation scores: intersection over union per part and their mean.
#include <Eigen/Core>
#include <vector>

namespace auvnet::eval {

struct PartIou {
  std::vector<double> per_part;  // IoU per part; NaN for a part neither labelling contains
  double mean = 0;               // the mean over the parts that are present (not NaN)
};

// Scores `predicted` against `truth` (one label per point, in 0 .. parts-1; points whose truth is
// negative are left out). A part counts as present when either labelling gives it to a point, so
// predicting a part the shape lacks costs an IoU of 0. Points are taken as equally weighted: pass
// area-weighted samples for an area-weighted score.
PartIou part_iou(const Eigen::VectorXi& truth, const Eigen::VectorXi& predicted, int parts);

}  // namespace auvnet::eval
