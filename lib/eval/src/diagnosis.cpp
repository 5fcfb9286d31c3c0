#include "auvnet/eval/diagnosis.h"

#include <opencv2/imgproc.hpp>
#include <string>

#include "auvnet/eval/iou.h"
#include "auvnet/eval/point_views.h"
#include "auvnet/texture/render.h"

namespace auvnet::eval {

cv::Mat diagnosis_sheet(const ShapeEval& exemplar, const ExemplarLabels& labels, const ShapeEval& target,
                        const DiagnosisOptions& options) {
  static const View views[] = {View::top, View::side, View::front};
  const auto row_of = [&](const std::vector<cv::Vec3b>& colours, const std::string& caption) {
    std::vector<cv::Mat> row;
    for (View view : views) {
      row.push_back(point_view(target.points, colours, view, options.view_width, options.view_height, options.radius));
    }
    cv::putText(row.front(), caption, {6, 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar::all(0), 1, cv::LINE_AA);
    return row;
  };
  std::vector<std::vector<cv::Mat>> rows;
  std::vector<std::string> row_labels{"truth"};
  std::vector<cv::Vec3b> truth_colours;
  for (Eigen::Index i = 0; i < target.truth.size(); ++i) truth_colours.push_back(part_colour(target.truth[i]));
  std::string parts;
  static const char* colour_names[] = {"grey", "blue", "orange", "green", "purple"};
  for (size_t p = 0; p < target.part_names.size(); ++p) {
    parts += std::string(p ? ", " : "") + target.part_names[p] + " " + colour_names[p % 5];
  }
  rows.push_back(row_of(truth_colours, target.name + ": " + parts));
  for (Method method : kMethods) {
    const Eigen::VectorXi predicted = carry_labels(method, exemplar, labels, target);
    const PartIou iou = part_iou(target.truth, predicted, static_cast<int>(target.part_names.size()));
    std::string caption = "from " + exemplar.name + ": mean IoU " + cv::format("%.3f", iou.mean) + " (";
    for (size_t p = 0; p < iou.per_part.size(); ++p) caption += cv::format(p ? " %.2f" : "%.2f", iou.per_part[p]);
    rows.push_back(row_of(correctness_colours(target.truth, predicted), caption + ")"));
    row_labels.push_back(method_name(method));
  }
  return texture::contact_sheet(rows, row_labels, {"top (x front)", "side (y up)", "front (z side)"});
}

}  // namespace auvnet::eval
