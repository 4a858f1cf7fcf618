#include "track/naive_odo.h"

#include <gtest/gtest.h>

#include "track/common.h"

namespace ka::track {
namespace {

TEST(NaiveOdo, AppliesTheOdometrySinceTheMeasurement) {
  NaiveOdoTracker t;
  t.Update(MakeBallMeasurement({2, 0}, 0.01, 0.02));
  // walk 0.1 m forward: the ball is 0.1 m closer
  t.Predict({0.1, 0, 0}, 0.02);
  EXPECT_NEAR(t.Estimate().pos_m.x, 1.9, 1e-12);
  EXPECT_NEAR(t.Estimate().pos_m.y, 0, 1e-12);
  // turn 90 degrees left: the ball is to the right
  t.Predict({0, 0, kPi / 2}, 0.02);
  EXPECT_NEAR(t.Estimate().pos_m.x, 0, 1e-12);
  EXPECT_NEAR(t.Estimate().pos_m.y, -1.9, 1e-12);
  EXPECT_EQ(t.Estimate().vel_mps, (Vec2{0, 0}));
}

TEST(NaiveOdo, CovarianceTurnsWithTheFrame) {
  NaiveOdoTracker t;
  t.Update(MakeBallMeasurement({2, 0}, 0.01, 0.03));  // ahead: x var 1e-4, y var 9e-4
  t.Predict({0, 0, kPi / 2}, 0.02);
  EXPECT_NEAR(t.Estimate().var_x, 9e-4, 1e-12);
  EXPECT_NEAR(t.Estimate().var_y, 1e-4, 1e-12);
}

TEST(NaiveOdo, AbsurdMotionResetsAndCounts) {
  NaiveOdoTracker t;
  t.Update(MakeBallMeasurement({2, 0}, 0.01, 0.02));
  t.Predict({1e6, 0, 0}, 0.02);
  EXPECT_FALSE(t.Estimate().valid);
  EXPECT_EQ(t.stats().divergence_resets, 1);
  t.Update(MakeBallMeasurement({2, 0}, 0.01, 0.02));
  t.Predict({0, std::nan(""), 0}, 0.02);
  EXPECT_FALSE(t.Estimate().valid);
  EXPECT_EQ(t.stats().divergence_resets, 2);
}

}  // namespace
}  // namespace ka::track
