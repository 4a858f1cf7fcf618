#include "motion/walk.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "geometry/geometry.h"

namespace ka::motion {
namespace {

Walk MakeWalk(int type = 0, const WalkParams& p = {}) { return Walk(*NaoModel::ForType(type), p); }

double YawOf(const FootPose& f) { return std::atan2(f.rotation(1, 0), f.rotation(0, 0)); }

// The planned feet never jump: between two cycles no ankle target moves more
// than 2.5 cm or turns more than 0.08 rad, under random commands that change
// mid-step, starting and stopping, for every type.
TEST(Walk, FootTrajectoriesAreContinuous) {
  Rng rng(3);
  for (int type = 0; type <= 4; ++type) {
    Walk w = MakeWalk(type);
    WalkRequest r;
    std::array<FootPose, 2> prev{w.Target(Side::kLeft), w.Target(Side::kRight)};
    for (int k = 0; k < 3000; ++k) {
      if (k % 37 == 0) r = {rng.Uniform(-0.3, 0.6), rng.Uniform(-0.2, 0.2), rng.Uniform(-1.5, 1.5)};
      if (k % 333 < 40) r = {};  // stops now and then
      w.Step(r);
      for (Side s : {Side::kLeft, Side::kRight}) {
        const FootPose t = w.Target(s);
        const int i = static_cast<int>(s);
        EXPECT_LE((t.ankle - prev[i].ankle).norm(), 0.025) << type << " cycle " << k;
        EXPECT_LE(std::abs(NormalizeAngle(YawOf(t) - YawOf(prev[i]))), 0.08) << type << " cycle " << k;
        // the hip yaw-pitch turns a foot only outwards
        EXPECT_GE(w.feet()[i].yaw * (s == Side::kLeft ? 1 : -1), -1e-12) << type << " cycle " << k;
        prev[i] = t;
      }
    }
  }
}

// The support foot stays on the ground; the swing foot lands at each step's end.
TEST(Walk, TheSwingFootLiftsAndLands) {
  const WalkParams p;
  Walk w = MakeWalk();
  const int cycles_per_step = static_cast<int>(std::lround(p.step_period_s / p.cycle_s));
  for (int k = 0; k < 10 * cycles_per_step; ++k) {
    w.Step({0.2, 0, 0});
    const int sup = static_cast<int>(w.support());
    EXPECT_EQ(w.feet()[sup].lift, 0.0);
    if (k % cycles_per_step == cycles_per_step / 2) {
      EXPECT_GT(w.feet()[1 - sup].lift, 0.95 * p.step_height_m);
    }
    if (k % cycles_per_step == cycles_per_step - 1) {
      EXPECT_NEAR(w.feet()[1 - sup].lift, 0.0, 1e-9);
    }
  }
}

// In steady state the odometry composes to the commanded displacement:
// whole steps of a constant command move the body by (v T, w T) per step.
TEST(Walk, OdometrySumsToTheCommandedDisplacement) {
  const WalkParams p;
  const double T = p.step_period_s;
  const int cycles_per_step = static_cast<int>(std::lround(T / p.cycle_s));
  for (const WalkRequest r : {WalkRequest{0.4, 0, 0}, WalkRequest{-0.2, 0, 0}, WalkRequest{0, 0.15, 0},
                              WalkRequest{0, -0.15, 0}, WalkRequest{0, 0, 1.0}, WalkRequest{0, 0, -1.0},
                              WalkRequest{0.3, 0.05, 0.5}, WalkRequest{-0.1, -0.1, -0.4}}) {
    Walk w = MakeWalk();
    for (int k = 0; k < 20 * cycles_per_step; ++k) w.Step(r);  // past the acceleration limits
    Pose2 odo, planned;
    const int steps = 10;
    for (int k = 0; k < steps * cycles_per_step; ++k) {
      w.Step(r);
      const WalkOdometry& o = w.odometry();
      odo = Compose(odo, Pose2{{o.dx_m, o.dy_m}, o.dtheta_rad});
      if (k % cycles_per_step == cycles_per_step - 1)
        planned = Compose(planned, Pose2{{r.vx_mps * T, r.vy_mps * T}, r.omega_rps * T});
    }
    EXPECT_NEAR(odo.p.x, planned.p.x, 1e-9) << r.vx_mps << " " << r.vy_mps << " " << r.omega_rps;
    EXPECT_NEAR(odo.p.y, planned.p.y, 1e-9) << r.vx_mps << " " << r.vy_mps << " " << r.omega_rps;
    EXPECT_NEAR(NormalizeAngle(odo.theta - planned.theta), 0.0, 1e-9) << r.omega_rps;
    if (r.omega_rps == 0) {
      EXPECT_NEAR(odo.p.x, r.vx_mps * steps * T, 1e-9);
      EXPECT_NEAR(odo.p.y, r.vy_mps * steps * T, 1e-9);
    }
  }
}

// Positive omega turns the body counter-clockwise: positive odometry yaw,
// the left foot turned out (positive yaw) when it lands, the right foot
// turned out (negative) as it supports, and a supporting foot turns
// clockwise in the torso frame (the body turns over it). Negative omega mirrors it.
TEST(Walk, TurningSign) {
  for (const double omega : {0.8, -0.8}) {
    Walk w = MakeWalk();
    double yaw = 0, lead_max = 0, trail_max = 0;
    for (int k = 0; k < 200; ++k) {
      const Side sup = w.support();
      const double before = w.feet()[static_cast<int>(sup)].yaw;
      w.Step({0, 0, omega});
      yaw += w.odometry().dtheta_rad;
      if (k > 0 && w.support() == sup && w.phase() > 0.01) {
        const double turned = w.feet()[static_cast<int>(sup)].yaw - before;
        EXPECT_LT(turned * omega, 0.0) << "cycle " << k;
      }
      const Side lead = omega > 0 ? Side::kLeft : Side::kRight;
      lead_max = std::max(lead_max, std::abs(w.feet()[static_cast<int>(lead)].yaw));
      trail_max = std::max(trail_max, std::abs(w.feet()[1 - static_cast<int>(lead)].yaw));
    }
    EXPECT_GT(yaw * omega, 0.0);
    EXPECT_NEAR(yaw, omega * 200 * 0.02, 0.5);
    EXPECT_GT(lead_max, 0.1);   // the lead foot opens
    EXPECT_GT(trail_max, 0.1);  // the other is carried out as it supports
  }
}

// No command: the robot stands still; a command that ends brings the feet
// together within a few steps and the walk stands again.
TEST(Walk, ZeroCommandStandsStill) {
  Walk w = MakeWalk();
  const auto stance = w.legs();
  for (int k = 0; k < 50; ++k) {
    w.Step({});
    EXPECT_TRUE(w.standing());
    EXPECT_EQ(w.odometry().dx_m, 0.0);
    EXPECT_EQ(w.odometry().dtheta_rad, 0.0);
    EXPECT_EQ(w.legs(), stance);
  }
  for (int k = 0; k < 100; ++k) w.Step({0.4, 0.1, 0.5});
  EXPECT_FALSE(w.standing());
  int k = 0;
  while (!w.standing() && k < 200) {
    w.Step({});
    ++k;
  }
  EXPECT_TRUE(w.standing());
  EXPECT_LT(k, 100);  // slowed down and closed within 2 s
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(w.feet()[i].x, 0.0, 1e-12);
    EXPECT_NEAR(w.feet()[i].y, 0.0, 1e-12);
    EXPECT_NEAR(w.feet()[i].yaw, 0.0, 1e-12);
  }
  w.Step({});
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < kNumLegJoints; ++j) EXPECT_NEAR(w.legs()[s][j], stance[s][j], 1e-6);
}

// The request reaches the steps gradually: at most the acceleration limit per step.
TEST(Walk, CommandChangesAreLimited) {
  const WalkParams p;
  Walk w = MakeWalk();
  double last = 0;
  for (int k = 0; k < 300; ++k) {
    w.Step({0.5, 0, 0});
    EXPECT_LE(w.step().dx_m - last, p.accel_x_m + 1e-12);
    last = w.step().dx_m;
  }
  EXPECT_NEAR(last, p.max_step_x_m, 1e-12);
}

// Forward, sideways and turning at their limits together: the step is scaled
// down along its own direction, so that its shares of the three limits make a
// vector of length walk.max_combined; one axis alone still reaches its limit.
TEST(Walk, StepsAtEveryLimitAtOnceAreScaledDown) {
  const WalkParams p;
  Walk w = MakeWalk();
  for (int k = 0; k < 300; ++k) w.Step({10, 10, 10});
  const WalkOdometry s = w.step();
  const double length = std::hypot(s.dx_m / p.max_step_x_m, s.dy_m / p.max_step_y_m, s.dtheta_rad / p.max_turn_rad);
  EXPECT_NEAR(length, p.max_combined, 1e-9);
  EXPECT_NEAR(s.dx_m / p.max_step_x_m, s.dtheta_rad / p.max_turn_rad, 1e-9);  // its direction kept
  EXPECT_NEAR(s.dx_m / p.max_step_x_m, s.dy_m / p.max_step_y_m, 1e-9);
  Walk straight = MakeWalk();
  for (int k = 0; k < 300; ++k) straight.Step({10, 0, 0});
  EXPECT_NEAR(straight.step().dx_m, p.max_step_x_m, 1e-12);
  WalkParams loose;
  loose.max_combined = 1.8;  // above sqrt(3): no scaling
  Walk corner = MakeWalk(0, loose);
  for (int k = 0; k < 300; ++k) corner.Step({10, 10, 10});
  EXPECT_NEAR(corner.step().dx_m, p.max_step_x_m, 1e-12);
}

// With the gyro: the odometry's turn is the measured one, and a turn the
// body does not make is asked for again in the next steps.
TEST(Walk, GyroFeedbackCorrectsTheHeading) {
  WalkParams p;
  p.yaw_feedback = 0.5;
  Walk w = MakeWalk(0, p);
  BodySensors b;
  b.gyro_rps.z() = 0.2;  // the body turns at 0.2 rad/s of the 0.5 asked
  double max_turn = 0;
  for (int k = 0; k < 200; ++k) {
    w.Step({0, 0, 0.5}, &b);
    if (!w.standing()) {
      EXPECT_NEAR(w.odometry().dtheta_rad, 0.2 * p.cycle_s, 1e-12);
    }
    max_turn = std::max(max_turn, w.step().dtheta_rad);
  }
  EXPECT_GT(max_turn, 0.5 * p.step_period_s + 0.05);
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
      if (k % 45 == 0) r = {rng.Uniform(-0.3, 0.6), rng.Uniform(-0.2, 0.2), rng.Uniform(-1.5, 1.5)};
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
  p = {};
  p.accel_x_m = 0;
  EXPECT_FALSE(p.Validate().ok());
  p = {};
  p.max_combined = 0;
  EXPECT_FALSE(p.Validate().ok());
}

}  // namespace
}  // namespace ka::motion
