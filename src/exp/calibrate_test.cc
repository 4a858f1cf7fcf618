#include "exp/calibrate.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

namespace ka::exp {
namespace {

std::map<std::string, Estimate> ByKey(const std::vector<Estimate>& v) {
  std::map<std::string, Estimate> m;
  for (const Estimate& e : v) m[e.key] = e;
  return m;
}

// A forward walk of `seconds`: a linear ramp to `v` m/s over `ramp_s`, the
// torso rolling `roll` rad at `f` Hz, the odometry reporting `odo_gain`
// times the true distance, the IMU's pitch `lean` rad behind the truth.
WalkTrial Forward(double v, double ramp_s, double seconds, double roll, double f, double odo_gain, double lean) {
  WalkTrial w;
  w.name = "forward";
  w.command = {2.0, 0, 0};
  for (int i = 0; i * 0.02 <= seconds + 1e-9; ++i) {
    const double t = i * 0.02;
    const double x = t < ramp_s ? 0.5 * v / ramp_s * t * t : 0.5 * v * ramp_s + v * (t - ramp_s);
    WalkSample s;
    s.t_s = t;
    s.truth = {{-4 + x, 1.0}, 0};
    s.odometry = {{x * odo_gain, 0}, 0};
    s.roll_rad = roll * std::sin(2 * kPi * f * t + 0.3);
    s.imu_roll_rad = s.roll_rad;
    s.imu_pitch_rad = -lean;
    w.samples.push_back(s);
  }
  return w;
}

TEST(Calibrate, WalkSpeedRampOdometryAndSwayComeBackFromTheirTrials) {
  CalibrationResult r;
  WalkTrial standing;
  standing.name = "standing";
  for (int i = 0; i < 100; ++i) standing.samples.push_back({i * 0.02, {{-4, 0}, 0}, 0, 0, 0.001, -0.001, {}});
  r.walks.push_back(standing);
  r.walks.push_back(Forward(0.45, 1.0, 8.0, 0.05, 2.5, 1.0 / 0.9, 0.1));
  r.walks.push_back(Forward(0.45, 1.0, 8.0, 0.05, 2.5, 1.0 / 0.9, 0.1));
  // turning at 1.5 rad/s: the heading wraps at +-pi several times
  WalkTrial turn;
  turn.name = "turn_left";
  turn.command = {0, 0, 3.0};
  for (int i = 0; i * 0.02 <= 8.0 + 1e-9; ++i) {
    const double t = i * 0.02;
    WalkSample s;
    s.t_s = t;
    s.truth = {{-4, 0}, NormalizeAngle(1.5 * t)};
    s.odometry = {{0, 0}, NormalizeAngle(1.5 * t)};
    turn.samples.push_back(s);
  }
  r.walks.push_back(turn);
  const auto e = ByKey(EstimateRobot(r, sim::RobotParams{}));
  EXPECT_NEAR(e.at("robot.max_turn_rps").value, 1.5, 1e-6);
  EXPECT_NEAR(e.at("robot.motion_turn_scale_mean").value, 1.0, 1e-9);
  EXPECT_NEAR(e.at("robot.max_forward_mps").value, 0.45, 1e-3);
  EXPECT_EQ(e.at("robot.max_forward_mps").n, 2);
  // a linear ramp: its gait-cycle means reach 90 % when the ramp does
  EXPECT_NEAR(e.at("robot.accel_mps2").value, 0.45, 0.03);
  EXPECT_NEAR(e.at("robot.motion_scale_mean").value, 0.9, 1e-3);
  EXPECT_NEAR(e.at("robot.motion_drift_sd_mps").value, 0.0, 1e-3);
  EXPECT_NEAR(e.at("robot.sway_roll_rad").value, 0.05, 0.003);
  EXPECT_NEAR(e.at("robot.step_frequency_hz").value, 2.5, 0.15);
  EXPECT_NEAR(e.at("robot.imu_lean_forward_rad").value, 0.1, 1e-9);
  EXPECT_NEAR(e.at("robot.imu_error_standing_rad").value, 0.001, 1e-9);
  // no trials of a kind: nothing adopted for it
  EXPECT_FALSE(e.at("robot.max_backward_mps").adopt);
}

TEST(Calibrate, KickZoneIsTheHitsExtentAndDistanceTheZoneKicks) {
  CalibrationResult r;
  const double cx = 0.2, cy = -0.055;
  r.kick_centre = {cx, cy};
  for (int ix = -4; ix <= 4; ++ix) {
    for (int iy = -4; iy <= 4; ++iy) {
      KickTrial t;
      t.offset_x_m = 0.02 * ix;
      t.offset_y_m = 0.02 * iy;
      t.ball_x_m = cx + t.offset_x_m;
      t.ball_y_m = cy + t.offset_y_m;
      t.miss = std::abs(ix) > 2 || std::abs(iy) > 1;
      t.distance_m = t.miss ? 0 : 3;
      t.duration_s = 2;
      t.contact_s = t.miss ? -1 : 1;
      r.kick_grid.trials.push_back(t);
    }
  }
  for (int i = 0; i < 20; ++i) {
    KickTrial t;
    t.offset_y_m = 0.001 * (i - 10);
    t.ball_x_m = cx;
    t.ball_y_m = cy + t.offset_y_m;
    t.distance_m = i % 2 ? 2.9 : 3.1;
    t.direction_rad = 0.08 + 2.0 * t.offset_y_m;  // 2 rad per metre off the centre
    t.duration_s = 3;
    t.contact_s = 1.3;
    t.fell = i == 0;
    r.kick_zone.trials.push_back(t);
  }
  const auto e = ByKey(EstimateRobot(r, sim::RobotParams{}));
  EXPECT_NEAR(e.at("robot.kick_zone_min_x_m").value, 0.2 - 0.04 - 0.01, 1e-9);
  EXPECT_NEAR(e.at("robot.kick_zone_max_x_m").value, 0.2 + 0.04 + 0.01, 1e-9);
  EXPECT_NEAR(e.at("robot.kick_foot_y_m").value, 0.055, 1e-9);
  EXPECT_NEAR(e.at("robot.kick_zone_half_width_m").value, 0.03, 1e-9);
  EXPECT_NEAR(e.at("robot.kick_max_distance_m").value, 3.0, 1e-9);
  EXPECT_EQ(e.at("robot.kick_min_distance_m").value, e.at("robot.kick_max_distance_m").value);
  EXPECT_NEAR(e.at("robot.kick_inward_rad").value, 0.08 - 0.001, 1e-9);
  EXPECT_NEAR(e.at("robot.kick_offcentre_gain").value, 2.0, 1e-6);
  EXPECT_NEAR(e.at("robot.kick_direction_sd_rad").value, 0.0, 1e-6);
  EXPECT_NEAR(e.at("robot.kick_fall_probability").value, 1.0 / (81 + 20), 1e-12);
  EXPECT_NEAR(e.at("robot.kick_contact_s").value, 1.3, 1e-9);
}

TEST(Calibrate, ContactFallsAreCountedPerRobotMeetingHard) {
  CalibrationResult r;
  r.contacts.push_back({"into_standing", true, 0.5, 0.2, 1, 0, 0, 0.1});
  r.contacts.push_back({"head_on", true, 0.9, 0.22, 0, 1, 4.0, 0.3});
  r.contacts.push_back({"into_crossing", true, 0.1, 0.24, 1, 0, 6.0, 0.0});  // too slow to count at impact
  r.contacts.push_back({"into_crossing", false, 0, 1.5, 0, 0, 0, 0});
  const auto e = ByKey(EstimateRobot(r, sim::RobotParams{}));
  // 1 of the 4 robots meeting faster than 0.3 m/s fell, at closing speeds summing to 2 x (0.5 + 0.9)
  EXPECT_NEAR(e.at("robot.collision_fall_per_mps").value, 1.0 / 2.8, 1e-12);
  EXPECT_EQ(e.at("robot.collision_fall_per_mps").n, 4);
  EXPECT_EQ(e.at("robot.collision_fall_probability").value, 0.0);
  EXPECT_NEAR(e.at("robot.push_fall_rate_per_s").value, 0.1, 1e-12);  // 1 fall in 10 robot-seconds
  EXPECT_NEAR(e.at("robot.body_radius_m").value, 0.11, 1e-12);
}

}  // namespace
}  // namespace ka::exp
