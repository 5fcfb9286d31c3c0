#pragma once
// Where carried labels go wrong: one target shape's evaluated points, seen from the top, the side
// and the front, coloured by their true parts in the first row and then, one row per method
// (kMethods order), green where the method carried the right label and red where not.
#include <opencv2/core.hpp>
#include <vector>

#include "auvnet/eval/one_shot.h"

namespace auvnet::eval {

struct DiagnosisOptions {
  int view_width = 300, view_height = 150;  // pixels of each view
  int radius = 2;                           // splat radius in pixels
};

// The sheet (CV_8UC3 BGR; per row the three views side by side, captioned with the method and its
// IoU on this target, mean and per part) for the labels carried from `exemplar` (labels:
// prepare_exemplar's) to `target`.
cv::Mat diagnosis_sheet(const ShapeEval& exemplar, const ExemplarLabels& labels, const ShapeEval& target,
                        const DiagnosisOptions& options = {});

}  // namespace auvnet::eval
