#include "sim/robot.h"

#include <cmath>
#include <gtest/gtest.h>

namespace ka::sim {
namespace {

RobotParams Noiseless() {
  RobotParams p;
  p.motion_scale_sd = 0;
  p.motion_drift_sd_mps = 0;
  p.motion_turn_drift_sd_rps = 0;
  p.odometry_noise_sd = 0;
  p.motion_scale_mean = p.motion_turn_scale_mean = 1;
  return p;
}

// The torso's pose leaves the walking frame's only where the form asks: lying (back or front of
// where the robot stood, back over the feet by the get-up's end) and kicking (over the support foot).
TEST(Robot, TheTorsoMovesOffTheFeetOnlyLyingAndKicking) {
  RobotParams p;
  RobotState s;
  s.pose = {{1.0, 2.0}, kPi / 2};  // facing +y: its left is -x
  EXPECT_EQ(TorsoPose(s, p).p.x, 1.0);
  s.fallen_timer = 0.5;
  s.lying_offset = {-0.33, 0.1};
  // without the lying offset drawn the torso stays over the feet
  RobotState off = s;
  off.lying_offset = {};
  EXPECT_EQ(TorsoPose(off, p).p.x, 1.0);
  EXPECT_EQ(TorsoPose(off, p).p.y, 2.0);
  // lying: 0.33 m behind (-y here) and 0.1 m to the left (-x)
  EXPECT_NEAR(TorsoPose(s, p).p.x, 0.9, 1e-12);
  EXPECT_NEAR(TorsoPose(s, p).p.y, 1.67, 1e-12);
  s.fallen_timer = p.getup_time_s;  // the get-up's end: over the feet again
  EXPECT_NEAR(TorsoPose(s, p).p.y, 2.0, 1e-12);
  s.fallen_timer = -1;
  s.kick_timer = p.kick_duration_s / 2;
  s.kick.foot = Foot::kRight;
  p.kick_torso_shift_m = 0;
  EXPECT_EQ(TorsoPose(s, p).p.x, 1.0);  // the form off
  p.kick_torso_shift_m = 0.043;
  EXPECT_NEAR(TorsoPose(s, p).p.x, 1.0 - 0.043, 1e-12);  // a right-foot kick leans left
  s.kick.foot = Foot::kLeft;
  EXPECT_NEAR(TorsoPose(s, p).p.x, 1.0 + 0.043, 1e-12);
  EXPECT_EQ(TorsoPose(s, p).theta, s.pose.theta);
}

TEST(Robot, WalkRespectsSpeedAndAccelerationLimits) {
  const RobotParams p = Noiseless();
  RobotState s;
  Rng rng(1);
  Command c;
  c.walk.vx_mps = 5.0;  // far above the limit
  StepRobot(s, p, c, 0.02, rng);
  EXPECT_NEAR(s.vel_body.x, p.accel_mps2 * 0.02, 1e-12);
  for (int i = 0; i < 200; ++i) StepRobot(s, p, c, 0.02, rng);
  EXPECT_NEAR(s.vel_body.x, p.max_forward_mps, 1e-12);
  c.walk.vx_mps = -5.0;
  for (int i = 0; i < 200; ++i) StepRobot(s, p, c, 0.02, rng);
  EXPECT_NEAR(s.vel_body.x, -p.max_backward_mps, 1e-12);
}

TEST(Robot, NoiselessOdometryEqualsTrueMotion) {
  const RobotParams p = Noiseless();
  RobotState s;
  Rng rng(2);
  Command c;
  c.walk = {0.5, 0.1, 0.8};
  Pose2 belief;
  for (int i = 0; i < 300; ++i) {
    StepRobot(s, p, c, 0.02, rng);
    belief = Compose(belief, Pose2{{s.odometry.dx_m, s.odometry.dy_m}, s.odometry.dtheta_rad});
  }
  EXPECT_NEAR(belief.p.x, s.pose.p.x, 1e-4);
  EXPECT_NEAR(belief.p.y, s.pose.p.y, 1e-4);
  EXPECT_NEAR(NormalizeAngle(belief.theta - s.pose.theta), 0, 1e-9);
}

TEST(Robot, MotionNoiseMakesTruthDifferFromOdometry) {
  const RobotParams p;
  RobotState s;
  Rng rng(3);
  Command c;
  c.walk = {0.6, 0, 0.3};
  Pose2 belief;
  for (int i = 0; i < 500; ++i) {
    StepRobot(s, p, c, 0.02, rng);
    belief = Compose(belief, Pose2{{s.odometry.dx_m, s.odometry.dy_m}, s.odometry.dtheta_rad});
  }
  EXPECT_GT(Distance(belief.p, s.pose.p), 0.01);
}

TEST(Robot, NeckStaysInSimSparkLimitsAndSpeed) {
  const RobotParams p;
  RobotState s;
  Rng rng(4);
  Command c;
  c.neck_yaw_speed_rps = 100;  // clamped to 6.14 rad/s
  c.neck_pitch_speed_rps = -100;
  StepRobot(s, p, c, 0.02, rng);
  EXPECT_NEAR(s.neck_yaw, p.neck_max_speed_rps * 0.02, 1e-12);
  for (int i = 0; i < 100; ++i) StepRobot(s, p, c, 0.02, rng);
  EXPECT_DOUBLE_EQ(s.neck_yaw, p.neck_yaw_max_rad);
  EXPECT_DOUBLE_EQ(s.neck_pitch, p.neck_pitch_min_rad);
}

TEST(Robot, KickMotionBlocksWalkingUntilItEnds) {
  const RobotParams p = Noiseless();
  RobotState s;
  Rng rng(5);
  Command kick;
  kick.kick = KickCommand{};
  StepRobot(s, p, kick, 0.02, rng);
  EXPECT_TRUE(MotionBusy(s));
  Command walk;
  walk.walk.vx_mps = 0.5;
  int busy_cycles = 0;
  while (MotionBusy(s) && busy_cycles < 1000) {
    StepRobot(s, p, walk, 0.02, rng);
    EXPECT_EQ(s.vel_body.x, 0.0);
    ++busy_cycles;
  }
  EXPECT_NEAR(busy_cycles * 0.02, p.kick_duration_s, 0.03);
  StepRobot(s, p, walk, 0.02, rng);
  EXPECT_GT(s.vel_body.x, 0);
}

TEST(Robot, SwayGrowsWithWalkingAndIsZeroStanding) {
  const RobotParams p;
  RobotState s;
  Rng rng(6);
  Command stand;
  for (int i = 0; i < 50; ++i) StepRobot(s, p, stand, 0.02, rng);
  EXPECT_EQ(s.sway.roll_rad, 0);
  Command walk;
  walk.walk.vx_mps = 1;
  double max_roll = 0;
  for (int i = 0; i < 200; ++i) {
    StepRobot(s, p, walk, 0.02, rng);
    max_roll = std::max(max_roll, std::abs(s.sway.roll_rad));
  }
  EXPECT_GT(max_roll, 0.8 * p.sway_roll_rad);
  EXPECT_LE(max_roll, p.sway_roll_rad + 1e-12);
}

}  // namespace
}  // namespace ka::sim
