#include "motion/walk.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"

namespace ka::motion {
namespace {

Walk MakeWalk(int type = 0) { return Walk(*NaoModel::ForType(type), WalkParams{}); }

// The planned feet never jump: within a cycle each moves at most what a
// step's limits and the swing profile allow, across step boundaries too.
TEST(Walk, FootTrajectoriesAreContinuous) {
  const WalkParams p;
  // the swing's fastest point moves pi/2 x (2 x the largest offset) per step
  const double max_dx = 0.5 * 3.1416 * (p.max_step_x_m + 0.5 * p.max_step_x_m) * p.cycle_s / p.step_period_s * 1.01;
  const double max_dy = 0.5 * 3.1416 * (2 * p.max_step_y_m) * p.cycle_s / p.step_period_s * 1.01;
  const double max_dyaw = 0.5 * 3.1416 * (2 * p.max_turn_rad) * p.cycle_s / p.step_period_s * 1.01;
  Rng rng(3);
  for (int type = 0; type <= 4; ++type) {
    Walk w = MakeWalk(type);
    WalkRequest r;
    auto prev = w.feet();
    for (int k = 0; k < 3000; ++k) {
      if (k % 37 == 0) r = {rng.Uniform(-0.3, 0.4), rng.Uniform(-0.2, 0.2), rng.Uniform(-1.5, 1.5)};
      w.Step(r);
      for (int s = 0; s < 2; ++s) {
        EXPECT_LE(std::abs(w.feet()[s].x - prev[s].x), max_dx) << type << " cycle " << k;
        EXPECT_LE(std::abs(w.feet()[s].y - prev[s].y), max_dy) << type << " cycle " << k;
        EXPECT_LE(std::abs(w.feet()[s].yaw - prev[s].yaw), max_dyaw) << type << " cycle " << k;
        EXPECT_LE(std::abs(w.feet()[s].lift - prev[s].lift), p.step_height_m * 3.1416 * p.cycle_s / p.step_period_s * 1.01);
        // the hip yaw-pitch turns a foot only outwards
        EXPECT_GE(w.feet()[s].yaw * (s == 0 ? 1 : -1), -1e-12) << type << " cycle " << k;
      }
      prev = w.feet();
    }
  }
}

// The support foot stays on the ground; the swing foot lands at each step's end.
TEST(Walk, TheSwingFootLiftsAndLands) {
  Walk w = MakeWalk();
  const int cycles_per_step = 15;
  for (int k = 0; k < 10 * cycles_per_step; ++k) {
    w.Step({0.2, 0, 0});
    const int sup = static_cast<int>(w.support());
    EXPECT_EQ(w.feet()[sup].lift, 0.0);
    if (k % cycles_per_step == cycles_per_step / 2) EXPECT_GT(w.feet()[1 - sup].lift, 0.019);
    if (k % cycles_per_step == cycles_per_step - 1) EXPECT_NEAR(w.feet()[1 - sup].lift, 0.0, 1e-9);
  }
}

// Odometry integrates to the commanded velocity (within the step limits).
TEST(Walk, OdometryIsTheCommandedVelocity) {
  for (const WalkRequest r : {WalkRequest{0.25, 0, 0}, WalkRequest{0, 0.08, 0}, WalkRequest{0, -0.08, 0},
                              WalkRequest{0, 0, 0.8}, WalkRequest{0, 0, -0.8}, WalkRequest{-0.1, 0.05, 0.3}}) {  // within the step limits
    Walk w = MakeWalk();
    double x = 0, y = 0, th = 0;
    const int n = 300;  // 6 s, 20 steps
    for (int k = 0; k < n; ++k) {
      w.Step(r);
      x += w.odometry().dx_m;
      y += w.odometry().dy_m;
      th += w.odometry().dtheta_rad;
    }
    const double t = n * 0.02;
    // the first step starts from a stance; one step's worth of slack
    EXPECT_NEAR(x, r.vx_mps * t, 0.5 * 0.3 * std::abs(r.vx_mps) + 1e-9);
    EXPECT_NEAR(y, r.vy_mps * t, 2 * 0.3 * std::abs(r.vy_mps) + 1e-9);
    EXPECT_NEAR(th, r.omega_rps * t, 2 * 0.3 * std::abs(r.omega_rps) + 1e-9);
  }
}

// The legs reach every planned pose within their ranges, for every type.
TEST(Walk, TheLegsReachThePlan) {
  Rng rng(8);
  for (int type = 0; type <= 4; ++type) {
    const NaoModel model = *NaoModel::ForType(type);
    Walk w = MakeWalk(type);
    int failed = 0;
    WalkRequest r;
    for (int k = 0; k < 2000; ++k) {
      if (k % 45 == 0) r = {rng.Uniform(-0.2, 0.35), rng.Uniform(-0.15, 0.15), rng.Uniform(-1.2, 1.2)};
      w.Step(r);
      failed += !w.ik_ok();
      for (Side s : {Side::kLeft, Side::kRight}) {
        const LegGeometry& g = model.leg(s);
        for (int j = 0; j < kNumLegJoints; ++j) {
          EXPECT_GE(w.legs()[static_cast<int>(s)][j], g.joints[j].min_rad);
          EXPECT_LE(w.legs()[static_cast<int>(s)][j], g.joints[j].max_rad);
        }
      }
    }
    EXPECT_EQ(failed, 0) << "type " << type;
  }
}

TEST(Walk, BadParametersAreRefused) {
  WalkParams p;
  EXPECT_TRUE(p.Validate().ok());
  p.step_period_s = 0.01;
  EXPECT_FALSE(p.Validate().ok());
  p = {};
  p.max_turn_rad = -1;
  EXPECT_FALSE(p.Validate().ok());
}

}  // namespace
}  // namespace ka::motion
