#include "auvnet/eval/iou.h"

#include <gtest/gtest.h>

#include <cmath>

#include "auvnet/eval/error.h"

namespace auvnet::eval {
namespace {

TEST(PartIou, LabellingAgainstItselfIsOne) {
  Eigen::VectorXi labels(7);
  labels << 0, 0, 1, 2, 2, 2, 1;
  const PartIou iou = part_iou(labels, labels, 3);
  EXPECT_DOUBLE_EQ(iou.mean, 1.0);
  for (double v : iou.per_part) EXPECT_DOUBLE_EQ(v, 1.0);
}

TEST(PartIou, PermutedLabellingAsComputedByHand) {
  // truth     0 0 0 1 1 2          predicted: parts 0 and 1 swapped
  // predicted 1 1 1 0 0 2
  // part 0: intersection 0, union 5 -> 0; part 1: 0 / 5 -> 0; part 2: 1 / 1 -> 1; mean 1/3.
  Eigen::VectorXi truth(6), predicted(6);
  truth << 0, 0, 0, 1, 1, 2;
  predicted << 1, 1, 1, 0, 0, 2;
  const PartIou swapped = part_iou(truth, predicted, 3);
  EXPECT_DOUBLE_EQ(swapped.per_part[0], 0.0);
  EXPECT_DOUBLE_EQ(swapped.per_part[1], 0.0);
  EXPECT_DOUBLE_EQ(swapped.per_part[2], 1.0);
  EXPECT_DOUBLE_EQ(swapped.mean, 1.0 / 3.0);

  // One point of part 0 moved to part 1: part 0 = 2/3, part 1 = 2/3 (2 shared of 3 in the union).
  predicted << 0, 0, 1, 1, 1, 2;
  const PartIou moved = part_iou(truth, predicted, 3);
  EXPECT_DOUBLE_EQ(moved.per_part[0], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(moved.per_part[1], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(moved.mean, (2.0 / 3.0 + 2.0 / 3.0 + 1.0) / 3.0);
}

TEST(PartIou, AbsentPartsAreLeftOutUnlessPredicted) {
  Eigen::VectorXi truth(4), predicted(4);
  truth << 0, 0, 1, 1;  // no part 2 anywhere: not counted
  predicted = truth;
  EXPECT_TRUE(std::isnan(part_iou(truth, predicted, 3).per_part[2]));
  EXPECT_DOUBLE_EQ(part_iou(truth, predicted, 3).mean, 1.0);
  predicted << 0, 0, 1, 2;  // part 2 predicted on a shape without it: IoU 0 for it
  const PartIou wrong = part_iou(truth, predicted, 3);
  EXPECT_DOUBLE_EQ(wrong.per_part[2], 0.0);
  EXPECT_DOUBLE_EQ(wrong.per_part[1], 0.5);
  EXPECT_DOUBLE_EQ(wrong.mean, (1.0 + 0.5 + 0.0) / 3.0);
}

TEST(PartIou, UnlabelledTruthIsSkippedAndSizesMustMatch) {
  Eigen::VectorXi truth(3), predicted(3);
  truth << -1, 0, 0;
  predicted << 1, 0, 0;
  EXPECT_DOUBLE_EQ(part_iou(truth, predicted, 2).mean, 1.0);
  EXPECT_THROW(part_iou(truth, Eigen::VectorXi::Zero(2), 2), EvalError);
}

}  // namespace
}  // namespace auvnet::eval
