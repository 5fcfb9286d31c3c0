#pragma once
// The one-shot part segmentation protocol (paper Sec. 4.1): label one exemplar shape, carry its
// labels to every other shape, score per shape, average over shapes, repeat for several exemplars.
// Six ways of carrying labels, all on the same evaluated points of the same shapes, with the same
// exemplars and truth (only the exemplar's labelled faces or points carry labels):
//   learned      the exemplar's labels rasterised into its aligned chart images; a point reads the
//                label at its learned chart and texture coordinate
//   learned-uv   the label of the exemplar's nearest point in aligned texture space within the
//                same learned chart (over all charts where the exemplar has no point in it)
//   learned-box  as learned-uv, in texture coordinates and the box-scaled 3D position together
//                (texture_and_box): the aligned map read with the 3D frame
//   prior        as learned, through the prior alone (its chart rule and UV projection, no learning)
//   nearest      the label of the exemplar's nearest point in the normalised 3D frame
//   nearest-box  the same after scaling each shape's box of evaluated points to the unit cube per axis
#include <string>
#include <vector>

#include "auvnet/eval/label_images.h"
#include "auvnet/eval/shape_eval.h"
#include "auvnet/texture/chart_frames.h"

namespace auvnet::eval {

enum class Method { learned, learned_uv, learned_box, prior, nearest, nearest_box };
// The one list of methods: every table, JSON list and image follows its order.
inline constexpr Method kMethods[] = {Method::learned, Method::learned_uv, Method::learned_box, Method::prior,
                                      Method::nearest, Method::nearest_box};
std::string method_name(Method method);  // "learned", "learned-uv", "learned-box", "prior", "nearest", "nearest-box"

// An exemplar made ready for every method: its labels in the learned and in the prior chart images.
struct ExemplarLabels {
  LabelImages learned, prior;
  texture::ChartFrames prior_frame;
};

struct ExemplarScores {
  std::string exemplar;
  // Per method (kMethods order): per other shape its mean IoU, and the mean over those shapes.
  std::vector<std::vector<double>> shape_mean;
  std::vector<double> mean;
  std::vector<std::vector<double>> part_mean;  // per method, per part: mean IoU over the shapes with the part
  ExemplarLabels labels;                       // the exemplar's label images (for inspection)
};

// The prior's chart frames: each chart's box of the prior UV targets over all shapes' points,
// widened by `margin` of its size on every side (as the run's frames are fitted).
texture::ChartFrames prior_frames(const std::vector<ShapeEval>& shapes, int charts, double margin = 0.02);

// The exemplar's label images (`exemplar` must have been prepared with keep_mesh). `charts`: the
// run's chart count; `label_size`: the images' side. Throws EvalError for an exemplar without mesh.
ExemplarLabels prepare_exemplar(const ShapeEval& exemplar, int charts, const texture::ChartFrames& prior_frame,
                                int label_size);

// The labels `method` carries from `exemplar` to each of the target's evaluated points.
// Returns #P labels of target.points (-1: none carried).
Eigen::VectorXi carry_labels(Method method, const ShapeEval& exemplar, const ExemplarLabels& labels,
                             const ShapeEval& target);

// Scores every other shape of `shapes` against the exemplar `shapes[exemplar]` (which must have been
// prepared with keep_mesh). `charts`: the run's chart count.
ExemplarScores score_exemplar(const std::vector<ShapeEval>& shapes, size_t exemplar, int charts,
                              const texture::ChartFrames& prior_frame, int label_size);

}  // namespace auvnet::eval
