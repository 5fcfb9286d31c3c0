#pragma once
// The one-shot part segmentation protocol (paper Sec. 4.1): label one exemplar shape, carry its
// labels to every other shape, score per shape, average over shapes, repeat for several exemplars.
// Three ways of carrying labels, on the same points:
//   learned  the exemplar's labels rasterised into its aligned chart images; a point reads the
//            label at its learned chart and texture coordinate
//   prior    the same through the prior alone (its chart rule and UV projection, no learning)
//   nearest  the label of the exemplar's nearest point in the normalised 3D frame
#include <string>
#include <vector>

#include "auvnet/eval/label_images.h"
#include "auvnet/eval/shape_eval.h"
#include "auvnet/texture/chart_frames.h"

namespace auvnet::eval {

enum class Method { learned, prior, nearest };
inline constexpr Method kMethods[] = {Method::learned, Method::prior, Method::nearest};
std::string method_name(Method method);

struct ExemplarScores {
  std::string exemplar;
  // Per method (kMethods order): per other shape its mean IoU, and the mean over those shapes.
  std::vector<std::vector<double>> shape_mean;
  std::vector<double> mean;
  std::vector<std::vector<double>> part_mean;  // per method, per part: mean IoU over the shapes with the part
  LabelImages learned_labels, prior_labels;    // the exemplar's label images (for inspection)
};

// The prior's chart frames: each chart's box of the prior UV targets over all shapes' points,
// widened by `margin` of its size on every side (as the run's frames are fitted).
texture::ChartFrames prior_frames(const std::vector<ShapeEval>& shapes, int charts, double margin = 0.02);

// Scores every other shape of `shapes` against the exemplar `shapes[exemplar]` (which must have been
// prepared with keep_mesh). `charts`: the run's chart count.
ExemplarScores score_exemplar(const std::vector<ShapeEval>& shapes, size_t exemplar, int charts,
                              const texture::ChartFrames& prior_frame, int label_size);

}  // namespace auvnet::eval
