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
    if (kMethods[m] == Method::learned_box) {  // half of its coordinates mirrored: no one answer there
      EXPECT_EQ(scores.shape_mean[m].front(), 1.0);
      continue;
    }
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

// A shape of a few hand-placed points: one row per point of its 3D position (x only), truth,
// learned chart and texture coordinate, prior chart and prior UV (in the raw frame of
// hand_counted_frame: texture (t + 1) / 2).
struct HandPoint {
  double x;
  int truth;
  int learned_chart;
  Eigen::Vector2d learned_tex;
  int prior_chart;
  Eigen::Vector2d prior_tex;  // where it lands in the prior's texture
};

ShapeEval hand_made_shape(const std::string& name, const std::vector<HandPoint>& rows) {
  ShapeEval shape;
  shape.name = name;
  shape.part_names = {"below", "above"};
  const auto n = static_cast<Eigen::Index>(rows.size());
  shape.points = Eigen::MatrixXd::Zero(n, 3);
  shape.truth.resize(n);
  shape.learned_chart.resize(n);
  shape.prior_chart.resize(n);
  shape.learned_tex.resize(n, 2);
  shape.prior_uv.resize(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    const HandPoint& row = rows[static_cast<size_t>(i)];
    shape.points(i, 0) = row.x;
    shape.truth[i] = row.truth;
    shape.learned_chart[i] = row.learned_chart;
    shape.learned_tex.row(i) = row.learned_tex.transpose();
    shape.prior_chart[i] = row.prior_chart;
    shape.prior_uv.row(i) = (2.0 * row.prior_tex.array() - 1.0).matrix().transpose();
  }
  return shape;
}

// Both charts' prior frame: raw UV [-1, 1]^2 onto texture [0, 1]^2.
texture::ChartFrames hand_counted_frame() {
  texture::ChartFrames frame;
  frame.lo.assign(2, Eigen::Vector2d::Constant(-1));
  frame.hi.assign(2, Eigen::Vector2d::Constant(1));
  return frame;
}

// Every method's IoU on points placed by hand, counted by hand (two parts, two charts, label
// images of 16 texels; no point lies near a face border or a texel-centre diagonal).
//
// The exemplar is the unit square (checker_quad: face 0 below the diagonal v = u, part "below" = 0;
// face 1 above it, part 1). Its learned map is the identity in chart 0, so its learned label image
// reads 0 where v < u and 1 where v > u; chart 1 has no face, so reads -1. Its prior map mirrors u
// (texture (1 - x, y)) in prior chart 1: the prior label image reads 0 where u + v < 1, 1 where
// u + v > 1; prior chart 0 reads -1. Its four points (x; truth; learned texture coordinate, all
// chart 0): e0 (0; 0; .5 .4), e1 (1; 0; .9 .1), e2 (2; 1; .1 .9), e3 (4; 1; .3 .95).
//
// The target's four points, truth 0 0 1 1, and what each method gives them:
//   t  x    learned (chart, tex)  prior tex (chart 1)  learned  learned-uv     learned-box    prior  nearest  nearest-box
//   t0 2    0  .8  .2             .1 .3                 0       0 (e1 .14)     0 (e1 .083)    0      1 (e2)   0 (0 -> e0)
//   t1 2.4  1  .7  .1             .9 .7                 -1      0 (e1 .2, *)   0 (e1 .074, *) 1      1 (e2)   0 (.067 -> e0)
//   t2 6    0  .45 .55            .2 .4                 1       0 (e0 .16)     1 (e2 .273)    0      1 (e3)   1 (.667 -> e2)
//   t3 8    0  .2  .8             .8 .9                 1       1 (e2 .14)     1 (e3 .033)    1      1 (e3)   1 (1 -> e3)
// (*: the exemplar has no point in chart 1, so the nearest over all charts. nearest-box: x scaled
// to the unit box, the exemplar's 0 .25 .5 1, the target's 0 .067 .667 1. learned-box: squared
// distances over texture coordinates and box-scaled x together; t2 is nearer e0 in texture
// coordinates alone, nearer e2 once x counts: e0 .025 + .444, e2 .245 + .028.)
// IoU per part = |truth and predicted| / |truth or predicted|:
//   learned     [0 -1 1 1]  part 0: 1/2  part 1: 2/2  mean 3/4
//   learned-uv  [0 0 0 1]   part 0: 2/3  part 1: 1/2  mean 7/12
//   learned-box [0 0 1 1]   part 0: 1    part 1: 1    mean 1
//   prior       [0 1 0 1]   part 0: 1/3  part 1: 1/3  mean 1/3
//   nearest     [1 1 1 1]   part 0: 0/2  part 1: 2/4  mean 1/4
//   nearest-box [0 0 1 1]   part 0: 1    part 1: 1    mean 1
// (the prior points read through the learned image would give [1 0 1 1], 7/12: the prior must
// read its own images.) A third shape has one labelled point p0 (x 0; learned chart 0 .8 .2;
// prior .1 .3), which every method gives part 0, and one unlabelled point (x 4; .2 .8; .8 .9) that
// every method gives part 1: it must be left out, so part 1 is absent (NaN), the shape's mean 1,
// and each method's mean is (target + 1) / 2, its part 0 mean (target's + 1) / 2, its part 1 mean
// the target's alone.
TEST(OneShot, EveryMethodsIouOnHandPlacedPointsIsTheHandCountedOne) {
  using V2 = Eigen::Vector2d;
  ShapeEval exemplar = hand_made_shape("exemplar", {{0, 0, 0, V2(.5, .4), 1, V2(.5, .5)},
                                                    {1, 0, 0, V2(.9, .1), 1, V2(.5, .5)},
                                                    {2, 1, 0, V2(.1, .9), 1, V2(.5, .5)},
                                                    {4, 1, 0, V2(.3, .95), 1, V2(.5, .5)}});
  exemplar.aligned.mesh = test::checker_quad(1, 1);
  exemplar.aligned.mesh.FM = Eigen::Vector2i::Zero();
  exemplar.face_labels = Eigen::Vector2i(0, 1);
  exemplar.prior_face_chart = Eigen::Vector2i(1, 1);
  const Eigen::MatrixXd& V = exemplar.aligned.mesh.V;
  exemplar.prior_vertex_uv.resize(V.rows(), 2);
  for (Eigen::Index v = 0; v < V.rows(); ++v) exemplar.prior_vertex_uv.row(v) << 2 * (1 - V(v, 0)) - 1, 2 * V(v, 1) - 1;
  const std::vector<ShapeEval> shapes{
      hand_made_shape("target", {{2, 0, 0, V2(.8, .2), 1, V2(.1, .3)},
                                 {2.4, 0, 1, V2(.7, .1), 1, V2(.9, .7)},
                                 {6, 1, 0, V2(.45, .55), 1, V2(.2, .4)},
                                 {8, 1, 0, V2(.2, .8), 1, V2(.8, .9)}}),
      exemplar,
      hand_made_shape("part-0-only", {{0, 0, 0, V2(.8, .2), 1, V2(.1, .3)}, {4, -1, 0, V2(.2, .8), 1, V2(.8, .9)}})};

  const ExemplarScores scores = score_exemplar(shapes, 1, 2, hand_counted_frame(), 16);
  EXPECT_EQ(scores.exemplar, "exemplar");
  // kMethods order: learned, learned-uv, learned-box, prior, nearest, nearest-box.
  const std::vector<double> target{3.0 / 4, 7.0 / 12, 1.0, 1.0 / 3, 1.0 / 4, 1.0};
  const std::vector<double> target_part0{1.0 / 2, 2.0 / 3, 1.0, 1.0 / 3, 0.0, 1.0};
  const std::vector<double> target_part1{1.0, 1.0 / 2, 1.0, 1.0 / 3, 1.0 / 2, 1.0};
  ASSERT_EQ(scores.shape_mean.size(), target.size());
  for (size_t m = 0; m < target.size(); ++m) {
    const std::string name = method_name(kMethods[m]);
    ASSERT_EQ(scores.shape_mean[m].size(), 2u) << name;
    EXPECT_NEAR(scores.shape_mean[m][0], target[m], 1e-12) << name;
    EXPECT_NEAR(scores.shape_mean[m][1], 1.0, 1e-12) << name;
    EXPECT_NEAR(scores.mean[m], (target[m] + 1) / 2, 1e-12) << name;
    ASSERT_EQ(scores.part_mean[m].size(), 2u) << name;
    EXPECT_NEAR(scores.part_mean[m][0], (target_part0[m] + 1) / 2, 1e-12) << name;
    EXPECT_NEAR(scores.part_mean[m][1], target_part1[m], 1e-12) << name;
  }
  // The charts no exemplar face is in carry no label.
  EXPECT_EQ(scores.labels.learned.at(1, V2(.5, .5)), -1);
  EXPECT_EQ(scores.labels.prior.at(0, V2(.5, .5)), -1);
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
