#include "agent/world_model.h"

#include <cmath>
#include <gtest/gtest.h>

#include "track/ball_codec.h"
#include "track/factory.h"

namespace ka::agent {
namespace {

std::vector<std::unique_ptr<track::BallTracker>> Trackers() {
  std::vector<std::unique_ptr<track::BallTracker>> v;
  for (const auto& n : track::TrackerNames()) v.push_back(std::move(track::MakeTracker(n, {})).value());
  return v;
}

WorldModel::Config Cfg() {
  WorldModel::Config c;
  c.field = MakeFieldKnowledge(21, 14, 2.1, 0.8);
  return c;
}

// Percepts of a standing robot seeing the ball at `local` (exact polar).
sim::Percepts SeeBall(Vec2 local, std::int64_t cycle) {
  sim::Percepts p;
  p.cycle = cycle;
  p.time_s = 0.02 * static_cast<double>(cycle);
  p.neck_pitch_rad = -0.3;
  p.has_vision = true;
  const sim::CameraPose cam = sim::ComputeCameraPose({}, {}, 0, -0.3);
  const Spherical s = sim::WalkToCamera(cam, {local.x, local.y, 0.042});
  p.vision.ball = sim::Polar{s.distance, s.horizontal, s.vertical};
  return p;
}

TEST(WorldModel, MeasurementLandsWhereTheBallIs) {
  WorldModel wm(Cfg(), Trackers(), 2);
  wm.Reset({{1, 1}, kPi / 2}, 0);
  wm.Update(SeeBall({2.0, -0.5}, 0));
  ASSERT_TRUE(wm.measurement());
  EXPECT_NEAR(wm.measurement()->pos_m.x, 2.0, 1e-9);
  EXPECT_NEAR(wm.measurement()->pos_m.y, -0.5, 1e-9);
  // in the field: facing +y from (1, 1)
  EXPECT_NEAR(wm.ball().x, 1.5, 1e-9);
  EXPECT_NEAR(wm.ball().y, 3.0, 1e-9);
  for (int k = 0; k < wm.num_trackers(); ++k) EXPECT_TRUE(wm.tracker(k).Estimate().valid);
}

// Down, a ball seen is believed less: perception.sigma_fallen_m in quadrature with both sds.
TEST(WorldModel, ABallSeenDownIsBelievedLess) {
  const PerceptionParams pp;
  const auto up = MakeBallMeasurement({2.0, 0.5}, {}, pp, 0.02, false);
  const auto down = MakeBallMeasurement({2.0, 0.5}, {}, pp, 0.02, true);
  EXPECT_NEAR(down.sigma_range_m, std::hypot(up.sigma_range_m, pp.sigma_fallen_m), 1e-12);
  EXPECT_NEAR(down.sigma_cross_m, std::hypot(up.sigma_cross_m, pp.sigma_fallen_m), 1e-12);
  EXPECT_GT(down.sigma_cross_m, 5 * up.sigma_cross_m);
  EXPECT_EQ(down.pos_m.x, up.pos_m.x);
  PerceptionParams off = pp;
  off.sigma_fallen_m = 0;
  EXPECT_EQ(MakeBallMeasurement({2.0, 0.5}, {}, off, 0.02, true).sigma_cross_m, up.sigma_cross_m);
}

TEST(WorldModel, DownOnItsFeetTheCameraSitsAsHighAsTheLegsHoldIt) {
  WorldModel wm(Cfg(), Trackers(), 2);
  wm.Reset({{0, 0}, 0}, 0);
  const PerceptionParams pp = Cfg().perception;
  sim::Percepts p;
  p.has_vision = true;
  p.fallen = true;
  p.motion_busy = true;
  // the fall noticed on its back, no foot on the ground: the lying camera, behind where it stood
  p.torso = {0.0, -1.3, 0.0};
  wm.Update(p);
  EXPECT_LT(wm.camera().origin.z, 0.2);
  EXPECT_LT(wm.camera().origin.x, -0.3);
  EXPECT_NEAR(wm.self().p.x, 0.0, 1e-9);
  // the back get-up's squat: leaning forward on its feet, the legs holding the torso 0.2 m up,
  // straight above the believed body, which the first cycle on its feet moved back
  p.torso = {0.0, 0.35, 0.0};
  p.torso_height_m = 0.2;
  wm.Update(p);
  const sim::CameraPose squat = sim::ComputeLyingCameraPose({}, p.torso, 0, 0, 0.0, 0.2);
  EXPECT_NEAR(wm.camera().origin.z, squat.origin.z, 1e-9);
  EXPECT_NEAR(wm.camera().origin.x, squat.origin.x, 1e-9);
  EXPECT_NEAR(wm.camera().origin.y, squat.origin.y, 1e-9);
  EXPECT_NEAR(wm.self().p.x, -pp.feet_camera_back_shift_m, 1e-9);
  EXPECT_NEAR(wm.odometry().dx_m, -pp.feet_camera_back_shift_m, 1e-9);
  // once a fall: the next cycle on its feet does not move it again
  wm.Update(p);
  EXPECT_NEAR(wm.self().p.x, -pp.feet_camera_back_shift_m, 1e-9);
  EXPECT_NEAR(wm.odometry().dx_m, 0.0, 1e-9);
  // the legs' height unknown (no foot down), or the torso tilted past the limit: the lying camera again
  p.torso_height_m = -1;
  wm.Update(p);
  EXPECT_NEAR(wm.camera().origin.z, sim::ComputeLyingCameraPose({}, p.torso, 0, 0, 0, pp.lying_front_height_m).origin.z, 1e-9);
  p.torso_height_m = 0.2;
  p.torso.pitch_rad = (pp.feet_camera_max_tilt_deg + 5) * kDegToRad;
  wm.Update(p);
  EXPECT_NEAR(wm.camera().origin.z, sim::ComputeLyingCameraPose({}, p.torso, 0, 0, 0, pp.lying_front_height_m).origin.z, 1e-9);
  // the get-up's busy tail, the fallen flag cleared: still the legs' height
  p.fallen = false;
  p.torso = {0.0, 0.2, 0.0};
  p.torso_height_m = 0.3;
  wm.Update(p);
  EXPECT_NEAR(wm.camera().origin.z, sim::ComputeLyingCameraPose({}, p.torso, 0, 0, 0.0, 0.3).origin.z, 1e-9);
  // the motion over: the standing camera, whatever the legs say
  p.motion_busy = false;
  wm.Update(p);
  EXPECT_NEAR(wm.camera().origin.z, sim::ComputeCameraPose({}, p.torso, 0, 0).origin.z, 1e-9);
  // and a kick's busy cycles are not a get-up
  p.motion_busy = true;
  wm.Update(p);
  EXPECT_NEAR(wm.camera().origin.z, sim::ComputeCameraPose({}, p.torso, 0, 0).origin.z, 1e-9);

  // a fall noticed pitched forward: on its feet again, straight above where it stood; the ball
  // it saw stays where it was in the body's frame
  WorldModel front(Cfg(), Trackers(), 2);
  front.Reset({{1, 1}, kPi / 2}, 0);
  front.Update(SeeBall({1.0, 0.0}, 0));
  p = sim::Percepts{};
  p.fallen = true;
  p.motion_busy = true;
  p.torso = {0.0, 1.5, 0.0};
  front.Update(p);
  p.torso = {0.0, 0.35, 0.0};
  p.torso_height_m = 0.2;
  front.Update(p);
  EXPECT_NEAR(front.self().p.y, 1.0, 1e-9);
  EXPECT_NEAR(front.tracker(2).Estimate().pos_m.x, 1.0, 0.01);
  // after a back fall the body moved back along its heading (+y here), the ball ahead of it by as
  // much (the EKF; the naive tracker, the paper's, keeps the percept as it was)
  WorldModel back(Cfg(), Trackers(), 2);
  back.Reset({{1, 1}, kPi / 2}, 0);
  back.Update(SeeBall({1.0, 0.0}, 0));
  p.torso = {0.0, -1.3, 0.0};
  p.torso_height_m = -1;
  back.Update(p);
  p.torso = {0.0, 0.35, 0.0};
  p.torso_height_m = 0.2;
  back.Update(p);
  EXPECT_NEAR(back.self().p.x, 1.0, 1e-9);
  EXPECT_NEAR(back.self().p.y, 1.0 - pp.feet_camera_back_shift_m, 1e-9);
  EXPECT_NEAR(back.tracker(2).Estimate().pos_m.x, 1.0 + pp.feet_camera_back_shift_m, 0.01);
}

TEST(WorldModel, HeardBallIsUsedOnlyAfterTheFallbackTimeout) {
  WorldModel wm(Cfg(), Trackers(), 0);
  wm.Reset({{0, 0}, 0}, 0);
  wm.Update(SeeBall({1.0, 0}, 0));
  track::CommBall b;
  b.valid = true;
  b.pos_m = {4, 2};
  auto text = track::EncodeBall(b);
  ASSERT_TRUE(text.ok());
  int used_at = -1;
  for (int c = 1; c < 200; ++c) {
    b.cycle = c;
    sim::Percepts p;
    p.cycle = c;
    p.time_s = 0.02 * c;
    p.heard.push_back({p.time_s, false, true, 0, *track::EncodeBall(b)});
    wm.Update(p);
    if (wm.heard() && used_at < 0) used_at = c;
  }
  // 3 s = 150 cycles unseen (the paper)
  EXPECT_EQ(used_at, 151);
  EXPECT_NEAR(wm.ball().x, 4, 0.01);
  EXPECT_NEAR(wm.ball().y, 2, 0.01);
}

TEST(WorldModel, SaysItsBallOnlyWhenSeenRecently) {
  WorldModel wm(Cfg(), Trackers(), 0);
  wm.Reset({{0, 0}, 0}, 0);
  EXPECT_FALSE(wm.SayMessage());
  wm.Update(SeeBall({1.0, 0.2}, 0));
  auto msg = wm.SayMessage();
  ASSERT_TRUE(msg);
  auto back = track::DecodeBall(*msg);
  ASSERT_TRUE(back.ok());
  EXPECT_NEAR(back->pos_m.x, 1.0, 1e-3);
  for (int c = 1; c < 60; ++c) {
    sim::Percepts p;
    p.cycle = c;
    p.time_s = 0.02 * c;
    wm.Update(p);
  }
  EXPECT_FALSE(wm.SayMessage());
}

}  // namespace
}  // namespace ka::agent
