#include "simspark/sim_percepts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "simspark/fixtures_for_test.h"
#include "simspark/monitor.h"
#include "simspark/transcript.h"

namespace ka::simspark {
namespace {

TEST(SimPercepts, BallAheadOnTheGround) {
  // a ball 1 m ahead on the ground, neck straight: seen below the horizon
  const sim::CameraGeometry g;
  const double h = g.torso_height_m + g.neck_offset_z_m + g.head_offset_z_m;
  const sim::Polar pol{std::hypot(1.0, h - 0.04), 0, -std::atan2(h - 0.04, 1.0)};
  const Vec3 p = HeadPolarToTorso(pol, 0, 0, {});
  EXPECT_NEAR(p.x, 1, 1e-12);
  EXPECT_NEAR(p.y, 0, 1e-12);
  EXPECT_NEAR(p.z, 0.04, 1e-12);
}

TEST(SimPercepts, NeckYawTurnsTheBallIntoTheTorsoFrame) {
  // head turned 90 deg left; the ball straight ahead of the camera is to the torso's left
  const sim::Polar pol{2.0, 0, -0.2};
  const Vec3 p = HeadPolarToTorso(pol, kPi / 2, 0, {});
  EXPECT_NEAR(p.x, 0, 1e-9);
  EXPECT_GT(p.y, 1.9);
  // and the inverse projection gives the polar back
  const sim::CameraPose cam = sim::ComputeCameraPose({}, {}, kPi / 2, 0);
  const Spherical s = sim::WalkToCamera(cam, p);
  EXPECT_NEAR(s.distance, pol.distance_m, 1e-12);
  EXPECT_NEAR(s.horizontal, pol.horizontal_rad, 1e-12);
  EXPECT_NEAR(s.vertical, pol.vertical_rad, 1e-12);
}

TEST(SimPercepts, TiltFromARestingAccelerometer) {
  // the up direction of a torso pitched forward and rolled
  for (double pitch : {-0.3, 0.0, 0.2}) {
    for (double roll : {-0.1, 0.0, 0.25}) {
      const Vec3 up{-std::sin(pitch), std::sin(roll) * std::cos(pitch), std::cos(roll) * std::cos(pitch)};
      const sim::TorsoOrientation t = TiltFromAccelerometer(up * 9.81);
      EXPECT_NEAR(t.pitch_rad, pitch, 1e-12);
      EXPECT_NEAR(t.roll_rad, roll, 1e-12);
    }
  }
  // SimSpark's torso axes (x right, y forward) to ours (x forward, y left)
  EXPECT_EQ(FromServerTorsoFrame({1, 2, 3}), (Vec3{2, -1, 3}));
}

TEST(SimPercepts, ToPerceptsFromAMessage) {
  SexpDoc doc;
  AgentMessage m;
  ASSERT_TRUE(DecodeAgentMessage("(time (now 10.50))(GS (sl 0) (sr 0) (t 1.00) (pm PlayOn))"
                                 "(ACC (n torso) (a 0.00 0.00 9.81))(HJ (n hj1) (ax 30.00))(HJ (n hj2) (ax -10.00))"
                                 "(See (B (pol 2.00 10.00 -20.00)) (F1L (pol 5.00 1.00 2.00)) "
                                 "(P (team Red) (id 3) (head (pol 3.00 0.00 1.00))) (P (team Blue) (id 2)))"
                                 "(hear Red 1.00 -90.00 msg)(hear Blue 1.00 45.00 msg2)(hear Red 1.00 self me)",
                                 &doc, &m)
                  .ok());
  sim::Percepts p;
  ToPercepts(m, "Red", {}, &p);
  EXPECT_DOUBLE_EQ(p.time_s, 10.5);
  EXPECT_EQ(p.play_mode, sim::PlayMode::kPlayOn);
  EXPECT_NEAR(p.neck_yaw_rad, 30 * kDegToRad, 1e-15);
  EXPECT_NEAR(p.neck_pitch_rad, -10 * kDegToRad, 1e-15);
  EXPECT_FALSE(p.fallen);
  ASSERT_TRUE(p.has_vision && p.vision.ball);
  EXPECT_NEAR(p.vision.ball->horizontal_rad, 10 * kDegToRad, 1e-15);
  ASSERT_EQ(p.vision.players.size(), 2u);
  EXPECT_TRUE(p.vision.players[0].teammate);
  EXPECT_EQ(p.vision.players[0].unum, 3);
  EXPECT_FALSE(p.vision.players[1].teammate);
  ASSERT_EQ(p.heard.size(), 3u);
  EXPECT_TRUE(p.heard[0].teammate);
  EXPECT_NEAR(p.heard[0].direction_rad, -kPi / 2, 1e-15);
  EXPECT_FALSE(p.heard[1].teammate);
  EXPECT_TRUE(p.heard[2].self);
  // a torso lying on its back reads g along its own forward-backward axis
  ASSERT_TRUE(DecodeAgentMessage("(ACC (n torso) (a 0.00 -9.81 0.50))", &doc, &m).ok());
  ToPercepts(m, "Red", {}, &p);
  EXPECT_TRUE(p.fallen);
  EXPECT_FALSE(p.has_vision);
}

TEST(SimPercepts, RecordedBallPerceptsMatchTheMonitorsBall) {
  // the recorded percepts, placed in the field with the robot's true pose,
  // land on the monitor's ball: this checks every frame convention at once
  MonitorScene mon;
  std::map<long, Vec3> ball_at;  // game time in ms -> true ball
  std::optional<RobotTruth> alpha;
  const std::string monitor_text = testing::ReadFixture("pair_monitor.txt");
  for (std::string_view l : TranscriptLines(monitor_text)) {
    ASSERT_TRUE(mon.Apply(l).ok());
    if (mon.time_s() > 0) ball_at[std::lround(mon.time_s() * 1000)] = *mon.Ball();
    if (auto a = mon.Robot(Side::kLeft, 1)) alpha = a;
  }
  ASSERT_TRUE(alpha);
  SexpDoc doc;
  AgentMessage m;
  int compared = 0;
  double worst = 0, sum = 0;
  const std::string agent_text = testing::ReadFixture("pair_alpha.txt");
  for (std::string_view l : TranscriptLines(agent_text)) {
    ASSERT_TRUE(DecodeAgentMessage(l, &doc, &m).ok());
    if (!m.see.ball || m.game_state->game_time_s <= 0) continue;
    const auto it = ball_at.find(std::lround(m.game_state->game_time_s * 1000));
    if (it == ball_at.end()) continue;
    sim::Percepts p;
    ToPercepts(m, "Alpha", {}, &p);
    const Vec3 local = HeadPolarToTorso(*p.vision.ball, p.neck_yaw_rad, p.neck_pitch_rad, p.torso);
    const Vec2 global = ToGlobal(alpha->pose, XY(local));
    const double err = Distance(global, XY(it->second));
    worst = std::max(worst, err);
    sum += err;
    ++compared;
  }
  RecordProperty("mean_error_mm", std::to_string(1000 * sum / std::max(compared, 1)));
  RecordProperty("worst_error_mm", std::to_string(1000 * worst));
  ASSERT_GT(compared, 20);
  EXPECT_LT(sum / compared, 0.05);
  EXPECT_LT(worst, 0.15);
}

}  // namespace
}  // namespace ka::simspark
