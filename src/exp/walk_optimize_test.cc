#include "exp/walk_optimize.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ka::exp {
namespace {

// On a shifted, badly scaled sphere the (1+1)-ES finds the minimum, never
// gets worse, stays in the box, and repeats itself for a seed.
TEST(WalkOptimize, OnePlusOneEsMinimisesAToyFunction) {
  auto f = [](const std::vector<double>& x) {
    return std::pow(x[0] - 0.3, 2) + 100 * std::pow(x[1] + 0.2, 2) + std::pow(x[2] - 1.0, 2);
  };
  EsOptions o;
  o.evaluations = 400;
  o.seed = 7;
  const std::vector<double> lo{-1, -1, -1}, hi{1, 1, 0.8};
  const EsResult r = OnePlusOneEs(f, {0, 0, 0}, {0.2, 0.02, 0.2}, lo, hi, o);
  EXPECT_EQ(r.evaluations, 400);
  EXPECT_NEAR(r.best[0], 0.3, 0.02);
  EXPECT_NEAR(r.best[1], -0.2, 0.01);
  EXPECT_NEAR(r.best[2], 0.8, 1e-9);  // the box's edge
  for (std::size_t i = 1; i < r.history.size(); ++i) EXPECT_LE(r.history[i], r.history[i - 1]);
  const EsResult again = OnePlusOneEs(f, {0, 0, 0}, {0.2, 0.02, 0.2}, lo, hi, o);
  EXPECT_EQ(again.best, r.best);
}

// Random commands stay within the walk's limits and repeat for a seed.
TEST(WalkOptimize, RandomCommandsAreWithinTheLimits) {
  const motion::WalkParams p;
  Rng a(5), b(5);
  int stops = 0;
  for (int i = 0; i < 1000; ++i) {
    const motion::WalkRequest r = RandomWalkCommand(a, p);
    const motion::WalkRequest s = RandomWalkCommand(b, p);
    EXPECT_EQ(r.vx_mps, s.vx_mps);
    EXPECT_LE(r.vx_mps, p.max_step_x_m / p.step_period_s + 1e-12);
    EXPECT_GE(r.vx_mps, -p.max_step_back_m / p.step_period_s - 1e-12);
    EXPECT_LE(std::abs(r.vy_mps), p.max_step_y_m / p.step_period_s + 1e-12);
    EXPECT_LE(std::abs(r.omega_rps), p.max_turn_rad / p.step_period_s + 1e-12);
    stops += r.vx_mps == 0 && r.vy_mps == 0 && r.omega_rps == 0;
  }
  EXPECT_GT(stops, 50);
  EXPECT_LT(stops, 200);
}

// The tally: a straight segment's truth and odometry in its start frame.
TEST(WalkOptimize, TallyMeasuresInTheSegmentsFrame) {
  WalkTally t;
  t.Begin({0.5, 0, 0}, Pose2{{1, 2}, 1.5707963267948966});
  for (int k = 1; k <= 50; ++k) t.Add(Pose2{{1, 2 + 0.01 * k}, 1.5707963267948966}, {0.011, 0, 0}, 0.02);
  t.End();
  ASSERT_EQ(t.segments().size(), 1u);
  EXPECT_NEAR(t.segments()[0].truth.p.x, 0.5, 1e-9);
  EXPECT_NEAR(t.segments()[0].truth.p.y, 0.0, 1e-9);
  EXPECT_NEAR(t.MeanTrueVelocity().p.x, 0.5, 1e-9);
  EXPECT_NEAR(t.MeanOdometryErrorM(), 0.05, 1e-9);
  EXPECT_NEAR(t.OdometryErrorPerMetre(), 0.1, 1e-9);
}

}  // namespace
}  // namespace ka::exp
