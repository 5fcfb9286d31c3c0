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

TEST(Schedule, ThePriorGetsItsMinimumOfSteps) {
  // 5 cars at a tenth of the schedule: 1 prior epoch is 5 steps; 200 steps need 40 epochs.
  const learn::Schedule s = shapenet_cars().scaled(0.1).with_min_prior_steps(200, 5);
  EXPECT_EQ(s.stages[0].prior_epochs, 40);
  EXPECT_EQ(s.stages[0].epochs, 40);                 // the stage holds its prior
  EXPECT_EQ(s.stages[1].epochs, 4);                  // later stages untouched
  EXPECT_EQ(s.weights_at(39).prior, 1);
  EXPECT_EQ(s.weights_at(40).prior, 0);
  // Enough steps already (47 cars x 5 epochs): unchanged.
  EXPECT_EQ(shapenet_cars().with_min_prior_steps(200, 47).stages[0].prior_epochs, 5);
  EXPECT_EQ(shapenet_cars().with_min_prior_steps(200, 47).total_epochs(), 200);
  EXPECT_THROW(shapenet_cars().with_min_prior_steps(200, 0), learn::LearnError);
}

TEST(Schedule, EndsOfStages) {
  const learn::Schedule s = shapenet_cars();
  EXPECT_TRUE(s.ends_stage(19));
  EXPECT_FALSE(s.ends_stage(20));
  EXPECT_TRUE(s.ends_stage(59));
  EXPECT_TRUE(s.ends_stage(199));
  EXPECT_FALSE(s.ends_stage(0));
}

TEST(Schedule, TheBandsOpenEvenlyOverTheirStage) {
  learn::Schedule s{{{2, {}, -1}, {4, {}, -1}, {3, {}, -1}}};
  s.stages[0].bands = 0;  // shut through the first stage, open over the second, open in the third
  EXPECT_EQ(s.bands_at(0), 0);
  EXPECT_EQ(s.bands_at(1), 0);
  EXPECT_DOUBLE_EQ(s.bands_at(2), 0.25);
  EXPECT_DOUBLE_EQ(s.bands_at(4), 0.75);
  EXPECT_EQ(s.bands_at(5), 1);
  EXPECT_EQ(s.bands_at(8), 1);
  EXPECT_EQ(s.scaled(2).bands_at(7), 0.5);  // a scaled stage opens them over its scaled epochs (4 of 8)
  EXPECT_EQ(shapenet_cars().bands_at(0), 1);  // not given: open from the start
  s.stages[1].bands = 1.5;
  EXPECT_THROW(s.validate(), learn::LearnError);
}
