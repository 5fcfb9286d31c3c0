#include "auvnet/eval/diagnosis.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "auvnet/eval/iou.h"
#include "auvnet/eval/point_views.h"
#include "auvnet/texture/render.h"

namespace auvnet::eval {

namespace {
constexpr int kCaptionHeight = 18;  // pixels above each row's views
}  // namespace

cv::Mat diagnosis_sheet(const ShapeEval& exemplar, const ExemplarLabels& labels, const ShapeEval& target,
                        const DiagnosisOptions& options) {
  static const View views[] = {View::top, View::side, View::front};
  // One image per row: its caption over the three views side by side.
  const auto row_of = [&](const std::vector<cv::Vec3b>& colours, const std::string& caption) {
    std::vector<cv::Mat> views_of_row;
    for (View view : views) {
      views_of_row.push_back(point_view(target.points, colours, view, options.view_width, options.view_height, options.radius));
    }
    cv::Mat row;
    cv::hconcat(views_of_row, row);
    cv::copyMakeBorder(row, row, kCaptionHeight, 0, 0, 0, cv::BORDER_CONSTANT, cv::Scalar::all(255));
    cv::putText(row, caption, {6, kCaptionHeight - 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar::all(0), 1, cv::LINE_AA);
    return std::vector<cv::Mat>{row};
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
    for (size_t p = 0; p < iou.per_part.size(); ++p) {
      caption += (p ? ", " : "") + target.part_names[p] + cv::format(" %.2f", iou.per_part[p]);
    }
    rows.push_back(row_of(correctness_colours(target.truth, predicted), caption + "); green right, red wrong"));
    row_labels.push_back(method_name(method));
  }
  return texture::contact_sheet(rows, row_labels, {"seen from the top (x front, z down), the side (y up) and the front"});
}

}  // namespace auvnet::eval
