#include <gtest/gtest.h>

#include <cmath>

#include "auvnet/eval/error.h"
#include "auvnet/eval/iou.h"
#include "auvnet/eval/point_transfer.h"

namespace auvnet::eval {
namespace {

// n points in the unit cube, spread without ties (a fixed low-discrepancy sequence).
Eigen::MatrixXd spread_points(int n) {
  Eigen::MatrixXd points(n, 3);
  for (int i = 0; i < n; ++i) {
    points.row(i) << std::fmod(0.5 + i * 0.6180339887, 1.0), std::fmod(0.5 + i * 0.7548776662, 1.0),
        std::fmod(0.5 + i * 0.5698402910, 1.0);
  }
  return points;
}

TEST(UnitBox, ScalesEachAxisToTheUnitIntervalAndCentresAFlatOne) {
  Eigen::MatrixXd points(3, 3);
  points << 1, 5, 2, 3, 9, 2, 2, 7, 2;
  Eigen::MatrixXd expected(3, 3);
  expected << 0, 0, 0.5, 1, 1, 0.5, 0.5, 0.5, 0.5;
  EXPECT_TRUE(unit_box(points).isApprox(expected));
  EXPECT_THROW(unit_box(Eigen::MatrixXd::Zero(2, 2)), EvalError);
}

TEST(NearestLabels, AfterTheUnitBoxAPerAxisScaleCarriesLabelsExactlyWherePlainNearestFails) {
  const Eigen::MatrixXd exemplar = spread_points(400);
  Eigen::VectorXi labels(exemplar.rows());
  for (Eigen::Index i = 0; i < labels.size(); ++i) labels[i] = exemplar(i, 1) < 0.5 ? 0 : (exemplar(i, 0) < 0.3 ? 1 : 2);
  // The target: the same surface points stretched along x, squashed along y and moved, in another order.
  Eigen::MatrixXd target(exemplar.rows(), 3);
  Eigen::VectorXi truth(exemplar.rows());
  for (Eigen::Index i = 0; i < target.rows(); ++i) {
    const Eigen::Index from = (i * 7) % exemplar.rows();  // 7 is prime to 400: a permutation
    target.row(i) << 1.6 * exemplar(from, 0) - 0.3, 0.6 * exemplar(from, 1) - 0.2, exemplar(from, 2);
    truth[i] = labels[from];
  }
  const Eigen::VectorXi boxed = nearest_labels(unit_box(exemplar), labels, unit_box(target));
  EXPECT_EQ(boxed, truth);
  const Eigen::VectorXi plain = nearest_labels(exemplar, labels, target);
  EXPECT_LT(part_iou(truth, plain, 3).mean, 0.8);
}

TEST(NearestLabels, OnlyLabelledPointsCarryLabels) {
  Eigen::MatrixXd from(2, 3), to(1, 3);
  from << 0, 0, 0, 1, 0, 0;
  to << 0.1, 0, 0;
  EXPECT_EQ(nearest_labels(from, Eigen::Vector2i(-1, 4), to)[0], 4);
  EXPECT_EQ(nearest_labels(from, Eigen::Vector2i(-1, -1), to)[0], -1);
  EXPECT_THROW(nearest_labels(from, Eigen::VectorXi::Zero(3), to), EvalError);
}

TEST(ChartNearestLabels, AHandMadeMapReproducesTheLabelsWithinEachChart) {
  // Exemplar: a 6 x 6 grid of texture coordinates in each of two charts; labels by chart and place.
  const int side = 6;
  Eigen::VectorXi chart(2 * side * side), labels(chart.size());
  Eigen::MatrixXd tex(chart.size(), 2);
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < side * side; ++i) {
      const int row = k * side * side + i;
      chart[row] = k;
      tex.row(row) << (i % side + 0.5) / side, (i / side + 0.5) / side;
      labels[row] = k == 0 ? (tex(row, 0) < 0.5 ? 0 : 1) : (tex(row, 1) < 0.3 ? 2 : 0);
    }
  }
  // Target: the same places slightly moved (under half a grid step), in reverse order. The other
  // chart has a point at the very same coordinate: it must not be taken.
  const Eigen::Index n = chart.size();
  Eigen::VectorXi target_chart = chart.reverse(), truth = labels.reverse();
  Eigen::MatrixXd target_tex = tex.colwise().reverse();
  for (Eigen::Index i = 0; i < n; ++i) target_tex.row(i) += Eigen::RowVector2d(0.3, -0.2) / side * double(i % 3 - 1);
  EXPECT_EQ(chart_nearest_labels(chart, tex, labels, target_chart, target_tex), truth);
  // With the charts swapped on the target, the other chart's labels are read.
  const Eigen::VectorXi swapped = (1 - target_chart.array()).matrix();
  EXPECT_NE(chart_nearest_labels(chart, tex, labels, swapped, target_tex), truth);
}

TEST(ChartNearestLabels, APointInAChartWithoutLabelledExemplarPointsTakesTheNearestOverAllCharts) {
  Eigen::VectorXi chart(3), labels(3);
  Eigen::MatrixXd tex(3, 2);
  chart << 0, 1, 2;
  tex << 0.1, 0.1, 0.9, 0.9, 0.5, 0.5;
  labels << 3, 4, -1;  // chart 2 holds only an unlabelled point
  Eigen::VectorXi target_chart(5);
  Eigen::MatrixXd target_tex(5, 2);
  target_chart << 0, 0, 2, 2, 5;  // chart 5: none of the exemplar's points
  target_tex << 0.9, 0.9, 0.2, 0.2, 0.8, 0.7, 0.2, 0.3, 0.15, 0.1;
  EXPECT_EQ(chart_nearest_labels(chart, tex, labels, target_chart, target_tex),
            (Eigen::VectorXi(5) << 3, 3, 4, 3, 3).finished());
  EXPECT_EQ(chart_nearest_labels(chart, tex, Eigen::Vector3i::Constant(-1), target_chart, target_tex),
            Eigen::VectorXi::Constant(5, -1));
  EXPECT_THROW(chart_nearest_labels(chart, tex, labels, target_chart, tex), EvalError);
  EXPECT_THROW(chart_nearest_labels((-chart.array()).matrix(), tex, labels, target_chart, target_tex), EvalError);
}

TEST(ChartNearestLabels, TextureAndBoxCoordinatesLetThe3DPositionBreakATextureTie) {
  // Two exemplar points at one texture coordinate, at the two ends of the shape: texture
  // coordinates alone cannot tell them apart, texture_and_box can.
  Eigen::MatrixXd tex(2, 2), points(2, 3);
  tex << 0.5, 0.5, 0.5, 0.5;
  points << 0, 0, 0, 10, 2, 1;
  const Eigen::Vector2i chart(0, 0), labels(7, 8);
  const Eigen::MatrixXd joint = texture_and_box(tex, points);
  ASSERT_EQ(joint.cols(), 5);
  EXPECT_EQ(joint.row(1), (Eigen::RowVectorXd(5) << 0.5, 0.5, 1, 1, 1).finished());
  // The target is the same shape at twice the size, its points in the other order.
  Eigen::MatrixXd target_points = 2 * points.colwise().reverse();
  EXPECT_EQ(chart_nearest_labels(chart, joint, labels, chart, texture_and_box(tex, target_points)),
            Eigen::Vector2i(8, 7));
  EXPECT_THROW(texture_and_box(tex, points.topRows(1)), EvalError);
  EXPECT_THROW(chart_nearest_labels(chart, joint, labels, chart, tex), EvalError);
  EXPECT_THROW(chart_nearest_labels(chart, joint.leftCols(3), labels, chart, joint.leftCols(3)), EvalError);
}

}  // namespace
}  // namespace auvnet::eval
