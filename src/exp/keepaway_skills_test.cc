// The keepers' skills in the embedded simulator under perfect perception
// (no vision, IMU, motion, odometry or kick noise), and the rule that an
// agent acts on its percepts, not on the world state.
#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "agent/world_model.h"
#include "exp/config.h"
#include "keepaway/agents.h"
#include "keepaway/skills.h"
#include "sim/simulator.h"
#include "track/factory.h"

namespace ka::exp {
namespace {

Config PerfectConfig() {
  Config c;
  auto& v = c.sim.vision;
  v.noise = false;
  v.calibration_max_m = 0;
  auto& r = c.sim.robot;
  r.motion_scale_sd = r.motion_drift_sd_mps = r.motion_turn_drift_sd_rps = 0;
  r.sway_roll_rad = r.sway_pitch_rad = r.sway_yaw_rad = 0;
  r.imu_error_standing_rad = r.imu_error_walking_rad = r.imu_error_noise_rad = 0;
  r.odometry_noise_sd = 0;
  r.kick_distance_sd = r.kick_direction_sd_rad = 0;
  r.kick_fall_probability = r.collision_fall_probability = 0;
  return c;
}

// A few robots with world models; robot 0 is driven by the test.
struct World {
  Config c;
  sim::Simulator sim;
  std::vector<std::unique_ptr<agent::WorldModel>> wms;
  std::vector<sim::Percepts> per;
  World(const Config& config, const std::vector<std::pair<sim::Team, Pose2>>& robots, Vec2 ball)
      : c(config), sim(config.sim, 3) {
    int left = 0, right = 0;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      sim.AddRobot(robots[i].first, robots[i].first == sim::Team::kLeft ? ++left : ++right, robots[i].second);
      std::vector<std::unique_ptr<track::BallTracker>> ts;
      ts.push_back(std::move(track::MakeTracker("ekf", c.track)).value());
      wms.push_back(std::make_unique<agent::WorldModel>(MakeWorldModelConfig(c), std::move(ts), 0));
      wms.back()->Reset(robots[i].second, 0);
    }
    per.resize(robots.size());
    sim.PlaceBall({ball.x, ball.y, c.sim.ball.rest_height_m});
  }
  // one cycle: robot 0 acts by `drive`, the others watch the ball
  void Cycle(const std::function<sim::Command(const agent::WorldModel&, const sim::Percepts&)>& drive) {
    for (int i = 0; i < sim.num_robots(); ++i) {
      sim.Sense(i, &per[i]);
      wms[i]->Update(per[i]);
      sim::Command cmd;
      if (i == 0) cmd = drive(*wms[i], per[i]);
      else agent::TrackBallWithHead(*wms[i], c.skill, per[i], &cmd);
      sim.Act(i, cmd);
    }
    sim.Step();
  }
  Vec2 ball() const { return XY(sim.truth().ball.pos); }
  Pose2 pose(int i) const { return sim.truth().robots[i].state.pose; }
};

sim::Command Headed(const agent::WorldModel& wm, const sim::Percepts& per, const Config& c, sim::WalkCommand walk) {
  sim::Command cmd;
  agent::TrackBallWithHead(wm, c.skill, per, &cmd);
  cmd.walk = walk;
  return cmd;
}

TEST(KeepawaySkills, GotoBallReachesAStaticBall) {
  const Config c = PerfectConfig();
  for (const Vec2 ball : {Vec2{2.0, 1.0}, Vec2{-1.5, 2.0}, Vec2{0.5, -2.5}}) {
    World w(c, {{sim::Team::kLeft, {{0, 0}, 0.3}}}, ball);
    for (int t = 0; t < 600; ++t)
      w.Cycle([&](const agent::WorldModel& wm, const sim::Percepts& per) {
        const keepaway::Beliefs b = keepaway::TakeBeliefs(wm);
        return Headed(wm, per, c, keepaway::GotoBall(wm, c.skill, c.keepaway.skill, keepaway::InterceptPoint(b, c.keepaway.skill)));
      });
    // at the ball, facing it, the ball left where it was
    const Pose2 me = w.pose(0);
    EXPECT_LT(Distance(me.p, w.ball()), c.keepaway.skill.possession_distance_m) << ball.x << "," << ball.y;
    EXPECT_LT(std::abs(NormalizeAngle(Heading(w.ball() - me.p) - me.theta)), 0.3);
    EXPECT_LT(Distance(w.ball(), ball), 0.1);
  }
}

TEST(KeepawaySkills, HoldBallKeepsTheBodyBetweenBallAndTaker) {
  const Config c = PerfectConfig();
  // the keeper at the ball on the far side from a standing taker
  const Vec2 ball{0, 0};
  // (takers in the keeper's view at the start: what it does not see it cannot hold against)
  for (const Vec2 taker : {Vec2{1.5, 0.5}, Vec2{0.8, 1.4}, Vec2{1.2, -1.0}}) {
    World w(c, {{sim::Team::kLeft, {{-0.25, -0.1}, 0.3}}, {sim::Team::kRight, {taker, Heading(ball - taker)}}}, ball);
    keepaway::PlayerMemory mem;
    mem.Reset(1, 1);
    for (int t = 0; t < 300; ++t)
      w.Cycle([&](const agent::WorldModel& wm, const sim::Percepts& per) {
        mem.Update(wm, true);
        std::optional<Vec2> tk;
        if (mem.takers[0].known) tk = mem.takers[0].pos;
        return Headed(wm, per, c, keepaway::HoldBall(wm, c.skill, c.keepaway.skill, wm.ball(), tk));
      });
    // the keeper on the segment from the ball to the taker, at the hold distance
    const Vec2 me = w.pose(0).p;
    ASSERT_TRUE(mem.takers[0].known) << "the taker was seen";
    EXPECT_LT(AngleAt(me, w.ball(), taker), 0.25);
    EXPECT_NEAR(Distance(me, w.ball()), c.keepaway.skill.hold_distance_m, 0.08);
  }
}

TEST(KeepawaySkills, APassArrivesWithinTolerance) {
  const Config c = PerfectConfig();
  constexpr double kToleranceM = 0.4;  // closest approach of the ball to the receiver
  for (const Vec2 receiver : {Vec2{3.0, 0.0}, Vec2{1.0, 2.6}, Vec2{-2.0, -1.5}}) {
    World w(c, {{sim::Team::kLeft, {{-0.3, 0.2}, 0.0}}, {sim::Team::kLeft, {receiver, 0}}}, {0, 0});
    bool kicked = false;
    double closest = 1e9;
    for (int t = 0; t < 500; ++t) {
      w.Cycle([&](const agent::WorldModel& wm, const sim::Percepts& per) {
        if (kicked) return Headed(wm, per, c, {});
        const keepaway::PassStep s = keepaway::PassBall(wm, c.skill, c.keepaway.skill, receiver);
        sim::Command cmd = Headed(wm, per, c, s.walk);
        if (s.kick && !per.motion_busy) cmd.kick = s.kick, kicked = true;
        return cmd;
      });
      if (w.sim.truth().kicks > 0) closest = std::min(closest, Distance(w.ball(), receiver));
    }
    ASSERT_TRUE(kicked);
    EXPECT_EQ(w.sim.truth().kicks, 1);
    EXPECT_LT(closest, kToleranceM) << "pass to " << receiver.x << "," << receiver.y;
  }
}

TEST(KeepawaySkills, TheAgentActsOnItsPerceptsNotOnTheWorld) {
  const Config c = PerfectConfig();
  World w(c, {{sim::Team::kLeft, {{0, 0}, 0}}}, {2.0, 0.0});
  auto drive = [&](const agent::WorldModel& wm, const sim::Percepts& per) {
    const keepaway::Beliefs b = keepaway::TakeBeliefs(wm);
    sim::Command cmd = Headed(wm, per, c, keepaway::GotoBall(wm, c.skill, c.keepaway.skill, keepaway::InterceptPoint(b, c.keepaway.skill)));
    cmd.neck_yaw_speed_rps = cmd.neck_pitch_speed_rps = 0;  // the head stays still: the camera looks ahead
    return cmd;
  };
  for (int t = 0; t < 10; ++t) w.Cycle(drive);
  ASSERT_LT(Distance(w.wms[0]->ball(), {2.0, 0.0}), 0.1);
  // the world moves the ball behind the robot, out of its camera's view: the agent cannot know
  w.sim.PlaceBall({-2.0, 0.0, c.sim.ball.rest_height_m});
  for (int t = 0; t < 250; ++t) w.Cycle(drive);
  EXPECT_LT(Distance(w.wms[0]->ball(), {2.0, 0.0}), 0.3) << "its belief stays where it saw the ball";
  EXPECT_LT(Distance(w.pose(0).p, {2.0, 0.0}), 0.5) << "it walked to where it believes the ball is";
}

}  // namespace
}  // namespace ka::exp
