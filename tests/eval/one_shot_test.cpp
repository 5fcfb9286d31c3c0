#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "auvnet/eval/diagnosis.h"
#include "auvnet/eval/error.h"
#include "auvnet/eval/one_shot.h"
#include "auvnet/eval/point_views.h"
#include "test_meshes.h"

namespace auvnet::eval {
namespace {

// The unit square (test::checker_quad: face 0 below the diagonal y = x, face 1 above) as a shape
// whose learned map and prior are both the identity: chart 0, texture coordinate (x, y). Its
// evaluated points lie on a grid away from the diagonal, labelled by their face.
ShapeEval square_shape(const std::string& name) {
  ShapeEval shape;
  shape.name = name;
  shape.part_names = {"below", "above"};
  shape.aligned.mesh = test::checker_quad(1, 1);
  shape.face_labels = Eigen::Vector2i(0, 1);
  shape.prior_face_chart = Eigen::Vector2i::Zero();
  shape.prior_vertex_uv = shape.aligned.mesh.V.leftCols(2);
  std::vector<Eigen::Vector2d> grid;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      if (std::abs(i - j) > 1) grid.emplace_back((i + 0.5) / 12, (j + 0.5) / 12);
  const auto n = static_cast<Eigen::Index>(grid.size());
  shape.points = Eigen::MatrixXd::Zero(n, 3);
  shape.truth.resize(n);
  for (Eigen::Index p = 0; p < n; ++p) {
    shape.points.row(p).head(2) = grid[static_cast<size_t>(p)].transpose();
    shape.truth[p] = grid[static_cast<size_t>(p)].y() < grid[static_cast<size_t>(p)].x() ? 0 : 1;
  }
  shape.learned_chart = shape.prior_chart = Eigen::VectorXi::Zero(n);
  shape.learned_tex = shape.prior_uv = shape.points.leftCols(2);
  return shape;
}

TEST(OneShot, EveryMethodReadsItsOwnMapOfTheSamePoints) {
  std::vector<ShapeEval> shapes{square_shape("exemplar"), square_shape("copy"), square_shape("mirrored")};
  // The mirrored shape's learned map sends each point to the other side of the diagonal: the two
  // readings of the learned map get every point wrong, the prior and 3D baselines none.
  shapes[2].learned_tex = shapes[2].learned_tex.rowwise().reverse().eval();
  const ExemplarScores scores = score_exemplar(shapes, 0, 1, prior_frames(shapes, 1), 64);
  ASSERT_EQ(scores.mean.size(), std::size(kMethods));
  for (size_t m = 0; m < std::size(kMethods); ++m) {
    const bool learned = kMethods[m] == Method::learned || kMethods[m] == Method::learned_uv;
    EXPECT_EQ(scores.shape_mean[m], (std::vector<double>{1.0, learned ? 0.0 : 1.0})) << method_name(kMethods[m]);
  }
  std::set<std::string> names;
  for (Method method : kMethods) names.insert(method_name(method));
  EXPECT_EQ(names.size(), std::size(kMethods));
  EXPECT_TRUE(names.count("learned-uv") && names.count("nearest-box"));

  // One row of views for the truth and one per method (each with a caption strip over it, lower
  // than half a view); three views per row.
  DiagnosisOptions options;
  options.view_width = 60;
  options.view_height = 50;
  const cv::Mat sheet = diagnosis_sheet(shapes[0], scores.labels, shapes[2], options);
  const int rows = 1 + static_cast<int>(std::size(kMethods));
  EXPECT_GE(sheet.rows, 50 * rows);
  EXPECT_LT(sheet.rows, 75 * rows);
  EXPECT_GE(sheet.cols, 3 * 60);
}

TEST(PointView, DrawsTheNearerPointInFrontAndFitsThePointsIntoTheImage) {
  Eigen::MatrixXd points(3, 3);
  points << 0, 0, 0, 0, 1, 0, 1, 0, 1;  // the first two at one place seen from the top
  const std::vector<cv::Vec3b> colours{{255, 0, 0}, {0, 0, 255}, {0, 255, 0}};
  const cv::Mat top = point_view(points, colours, View::top, 50, 30, 0);
  ASSERT_EQ(top.size(), cv::Size(50, 30));
  // Top view: x to the right, z down; scale 24 / 1 (the height with its margin), centred.
  const cv::Vec3b near = top.at<cv::Vec3b>(3, 13);
  EXPECT_EQ(near, cv::Vec3b(0, 0, 255));  // the higher point (y = 1), unshaded
  EXPECT_EQ(top.at<cv::Vec3b>(27, 37), cv::Vec3b(0, 140, 0));  // the lowest point (y = 0), darkened to 55 %
  EXPECT_EQ(top.at<cv::Vec3b>(15, 25), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(correctness_colours(Eigen::Vector3i(0, 1, -1), Eigen::Vector3i(0, 0, 0))[0], cv::Vec3b(60, 170, 40));
  EXPECT_THROW(point_view(points, {colours[0]}, View::side, 10, 10), EvalError);
}

}  // namespace
}  // namespace auvnet::eval
