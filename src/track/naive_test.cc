#include "track/naive.h"

#include <gtest/gtest.h>

#include "track/common.h"

namespace ka::track {
namespace {

TEST(Naive, InvalidUntilTheFirstMeasurement) {
  NaiveTracker t;
  EXPECT_FALSE(t.Estimate().valid);
  t.Predict({0.1, 0, 0.1}, 0.02);
  EXPECT_FALSE(t.Estimate().valid);
  t.Update(MakeBallMeasurement({2, 1}, 0.01, 0.02));
  EXPECT_TRUE(t.Estimate().valid);
  EXPECT_EQ(t.stats().updates, 1);
}

TEST(Naive, IgnoresOdometryAndKeepsTheLatestPercept) {
  NaiveTracker t;
  t.Update(MakeBallMeasurement({2, 1}, 0.01, 0.02));
  for (int i = 0; i < 10; ++i) t.Predict({0.05, 0.01, 0.2}, 0.02);
  EXPECT_EQ(t.Estimate().pos_m, (Vec2{2, 1}));
  EXPECT_EQ(t.Estimate().vel_mps, (Vec2{0, 0}));
  t.Update(MakeBallMeasurement({-1, 3}, 0.01, 0.02));
  EXPECT_EQ(t.Estimate().pos_m, (Vec2{-1, 3}));
}

TEST(Naive, CovarianceIsTheMeasurementsPolarShape) {
  NaiveTracker t;
  t.Update(MakeBallMeasurement({0, 2}, 0.01, 0.03));  // straight left: range along y
  EXPECT_NEAR(t.Estimate().var_x, 9e-4, 1e-15);
  EXPECT_NEAR(t.Estimate().var_y, 1e-4, 1e-15);
}

TEST(Naive, NanMeasurementResetsAndCounts) {
  NaiveTracker t;
  t.Update(MakeBallMeasurement({2, 1}, 0.01, 0.02));
  BallMeasurement bad = MakeBallMeasurement({std::nan(""), 1}, 0.01, 0.02);
  t.Update(bad);
  EXPECT_FALSE(t.Estimate().valid);
  EXPECT_EQ(t.stats().divergence_resets, 1);
}

}  // namespace
}  // namespace ka::track
