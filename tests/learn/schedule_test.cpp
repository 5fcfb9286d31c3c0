#include "auvnet/learn/schedule.h"

#include <gtest/gtest.h>

#include "auvnet/learn/error.h"

namespace learn = auvnet::learn;

namespace {

// ShapeNet cars (supplementary Sec. 2.5).
learn::Schedule shapenet_cars() {
  return {{{20, {1, 0.1, 10, 10, 1}, 5}, {40, {1, 0.1, 1, 10, 0}, -1}, {140, {1, 1, 100, 100, 0}, -1}}};
}

}  // namespace

TEST(Schedule, StagesAndThePriorCutOff) {
  const learn::Schedule s = shapenet_cars();
  EXPECT_EQ(s.total_epochs(), 200);
  EXPECT_EQ(s.weights_at(0).prior, 1);
  EXPECT_EQ(s.weights_at(4).prior, 1);
  EXPECT_EQ(s.weights_at(5).prior, 0);   // "w_p to 0 after 5 epochs in the first stage"
  EXPECT_EQ(s.weights_at(19).xyz, 10);
  EXPECT_EQ(s.stage_of(20), 1);
  EXPECT_EQ(s.weights_at(20).xyz, 1);
  EXPECT_EQ(s.weights_at(199).normal, 1);
  EXPECT_THROW(s.weights_at(200), learn::LearnError);
}

TEST(Schedule, ScalingKeepsEveryStage) {
  const learn::Schedule s = shapenet_cars().scaled(0.1);
  EXPECT_EQ(s.stages[0].epochs, 2);
  EXPECT_EQ(s.stages[0].prior_epochs, 1);  // 0.5 rounds away from zero
  EXPECT_EQ(s.stages[2].epochs, 14);
  EXPECT_EQ(shapenet_cars().scaled(0.001).total_epochs(), 3);  // at least one epoch each
  EXPECT_THROW(shapenet_cars().scaled(0), learn::LearnError);
}

TEST(Schedule, InvalidSchedulesAreRejected) {
  EXPECT_THROW(learn::Schedule{}.validate(), learn::LearnError);
  EXPECT_THROW((learn::Schedule{{{0, {}, -1}}}).validate(), learn::LearnError);
  EXPECT_THROW((learn::Schedule{{{2, {}, 3}}}).validate(), learn::LearnError);
  EXPECT_THROW((learn::Schedule{{{2, {1, -1, 1, 1, 0}, -1}}}).validate(), learn::LearnError);
}
