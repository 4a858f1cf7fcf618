#include "sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>

namespace ka::sim {
namespace {

SimParams Quiet() {
  SimParams p;
  p.robot.motion_scale_sd = 0;
  p.robot.motion_drift_sd_mps = 0;
  p.robot.motion_turn_drift_sd_rps = 0;
  p.robot.odometry_noise_sd = 0;
  p.robot.kick_fall_probability = 0;
  p.robot.kick_distance_sd = 0;
  p.robot.kick_direction_sd_rad = 0;
  p.robot.walk_fall_rate_per_s = 0;  // no fall unless a test asks for one
  p.robot.fall_turn_sd_rad = 0;
  p.robot.fall_shift_sd_m = 0;
  p.robot.back_fall_shift_m = 0;
  p.robot.getup_at_topple = false;
  p.robot.kick_turn_sd_rad = 0;
  p.robot.kick_big_turn_probability = 0;
  p.vision.noise = false;
  return p;
}

// Quiet, with a kick that topples its kicker at the ball's contact.
SimParams Toppling() {
  SimParams p = Quiet();
  p.robot.kick_fall_probability = 1;
  p.robot.kick_fall_after_contact_s = 0;
  return p;
}

TEST(Simulator, VisionEveryThirdCycleAtTheRobotsPhase) {
  Simulator sim(Quiet(), 1);
  sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
  sim.PlaceBall({2, 0, 0.04027});
  Percepts per;
  std::vector<std::int64_t> frames;
  for (int i = 0; i < 30; ++i) {
    sim.Sense(0, &per);
    if (per.has_vision) frames.push_back(per.cycle);
    sim.Act(0, {});
    sim.Step();
  }
  ASSERT_EQ(frames.size(), 10u);
  for (std::size_t k = 1; k < frames.size(); ++k) EXPECT_EQ(frames[k] - frames[k - 1], 3);
}

// A beam lands as SimSpark's does: uniformly within +-0.05 m and +-10 degrees
// of the command (simspark-measured.md), each robot its own draw.
TEST(Simulator, ABeamLandsNearItsCommandWithSimSparksNoise) {
  Simulator sim(SimParams{}, 5);
  const Pose2 cmd{{-2, 1}, 0.5};
  double max_dx = 0, max_dtheta = 0, sum_dx = 0;
  for (int i = 0; i < 400; ++i) {
    const int r = sim.BeamRobot(Team::kLeft, 1 + i % 11, cmd);
    const Pose2& p = sim.truth().robots[static_cast<std::size_t>(r)].state.pose;
    const double dx = p.p.x - cmd.p.x, dy = p.p.y - cmd.p.y, dt = NormalizeAngle(p.theta - cmd.theta);
    EXPECT_LE(std::abs(dx), 0.05);
    EXPECT_LE(std::abs(dy), 0.05);
    EXPECT_LE(std::abs(dt), 10 * kDegToRad + 1e-12);
    max_dx = std::max(max_dx, std::abs(dx));
    max_dtheta = std::max(max_dtheta, std::abs(dt));
    sum_dx += dx;
  }
  EXPECT_GT(max_dx, 0.045);               // the whole width is used
  EXPECT_GT(max_dtheta, 9 * kDegToRad);
  EXPECT_NEAR(sum_dx / 400, 0.0, 0.006);  // centred on the command
  // AddRobot stands exactly where it is told
  const int exact = sim.AddRobot(Team::kRight, 1, cmd);
  EXPECT_EQ(sim.truth().robots[static_cast<std::size_t>(exact)].state.pose.p.x, cmd.p.x);
}

TEST(Simulator, ActionActsWithSimSparksLatency) {
  // a neck command sent with the percepts of cycle n shows in those of n+2
  Simulator sim(Quiet(), 2);
  sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
  Percepts per;
  sim.Sense(0, &per);
  Command c;
  c.neck_yaw_speed_rps = 1.0;
  sim.Act(0, c);
  sim.Step();
  sim.Sense(0, &per);  // n+1: not yet
  EXPECT_EQ(per.neck_yaw_rad, 0);
  sim.Act(0, c);
  sim.Step();
  sim.Sense(0, &per);  // n+2
  EXPECT_NEAR(per.neck_yaw_rad, 0.02, 1e-12);
}

TEST(Simulator, BallAheadIsSeenWhereItIs) {
  Simulator sim(Quiet(), 3);
  sim.AddRobot(Team::kLeft, 1, {{-1, 0}, 0});
  sim.PlaceBall({1, 0.5, 0.04027});
  Percepts per;
  for (int i = 0; i < 3 && !per.has_vision; ++i) {
    sim.Sense(0, &per);
    sim.Act(0, {});
    if (!per.has_vision) sim.Step();
  }
  ASSERT_TRUE(per.vision.ball);
  const CameraPose cam = ComputeCameraPose({}, {}, 0, 0);
  const Vec3 w = CameraToWalk(cam, ToSpherical(*per.vision.ball));
  EXPECT_NEAR(w.x, 2.0, 0.01);  // rounding to 0.01 m / 0.01 deg
  EXPECT_NEAR(w.y, 0.5, 0.01);
  EXPECT_FALSE(per.vision.landmarks.empty());
}

TEST(Simulator, AlignedKickSendsTheBallAhead) {
  // a kick of any strength, without a bias
  SimParams params = Quiet();
  params.robot.kick_min_distance_m = 0;
  params.robot.kick_max_distance_m = 5;
  params.robot.kick_inward_rad = 0;
  params.robot.kick_zone_min_x_m = 0.09;
  params.robot.kick_zone_max_x_m = 0.23;
  Simulator sim(params, 4);
  sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
  const RobotParams& rp = sim.params().robot;
  sim.PlaceBall({0.16, -rp.kick_foot_y_m, 0.04027});
  Percepts per;
  Command kick;
  kick.kick = KickCommand{Foot::kRight, 0.0, 3.0};
  sim.Sense(0, &per);
  sim.Act(0, kick);
  for (int i = 0; i < 400; ++i) {
    sim.Step();
    sim.Sense(0, &per);
    sim.Act(0, {});
  }
  EXPECT_EQ(sim.truth().kicks, 1);
  const Vec3 b = sim.truth().ball.pos;
  EXPECT_NEAR(b.x, 0.16 + 3.0, 0.5);  // the kick's quality at the centre of the zone is ~1
  EXPECT_NEAR(b.y, -rp.kick_foot_y_m, 0.05);
}

TEST(Simulator, KickWithTheBallOutOfTheZoneMisses) {
  Simulator sim(Quiet(), 5);
  sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
  sim.PlaceBall({0.5, 0, 0.04027});
  Percepts per;
  Command kick;
  kick.kick = KickCommand{Foot::kRight, 0.0, 3.0};
  sim.Sense(0, &per);
  sim.Act(0, kick);
  for (int i = 0; i < 100; ++i) {
    sim.Step();
    sim.Sense(0, &per);
    sim.Act(0, {});
  }
  EXPECT_EQ(sim.truth().kicks, 0);
  EXPECT_EQ(sim.truth().kick_misses, 1);
  EXPECT_NEAR(sim.truth().ball.pos.x, 0.5, 1e-9);
}

TEST(Simulator, WalkingIntoTheBallPushesIt) {
  Simulator sim(Quiet(), 6);
  sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
  sim.PlaceBall({0.5, 0, 0.04027});
  Percepts per;
  Command walk;
  walk.walk.vx_mps = 0.7;
  for (int i = 0; i < 100; ++i) {
    sim.Sense(0, &per);
    sim.Act(0, walk);
    sim.Step();
  }
  const double gap = sim.truth().ball.pos.x - sim.truth().robots[0].state.pose.p.x;
  EXPECT_GE(gap, sim.params().robot.body_radius_m + sim.params().ball.radius_m - 1e-9);
  EXPECT_GT(sim.truth().ball.pos.x, 0.6);
}

TEST(Simulator, SayIsHeardNextCycleByTeammatesInRange) {
  Simulator sim(Quiet(), 7);
  sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
  sim.AddRobot(Team::kLeft, 2, {{3, 0}, 0});
  sim.AddRobot(Team::kRight, 1, {{-3, 0}, 0});
  Percepts per;
  Command say;
  say.say = "hello";
  for (int i = 0; i < 3; ++i) sim.Sense(i, &per), sim.Act(i, i == 0 ? say : Command{});
  sim.Step();
  for (int i = 0; i < 3; ++i) sim.Sense(i, &per), sim.Act(i, {});
  sim.Step();  // the command acts in this step (latency); heard next cycle
  sim.Sense(0, &per);
  ASSERT_EQ(per.heard.size(), 1u);
  EXPECT_TRUE(per.heard[0].self);
  sim.Sense(1, &per);
  ASSERT_EQ(per.heard.size(), 1u);
  EXPECT_TRUE(per.heard[0].teammate);
  EXPECT_EQ(per.heard[0].text, "hello");
  sim.Sense(2, &per);
  ASSERT_EQ(per.heard.size(), 1u);
  EXPECT_FALSE(per.heard[0].teammate);
}

TEST(Simulator, InvalidSayIsDropped) {
  Simulator sim(Quiet(), 8);
  sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
  Percepts per;
  Command say;
  say.say = "has (parens)";
  sim.Sense(0, &per);
  sim.Act(0, say);
  sim.Step();
  sim.Sense(0, &per);
  sim.Act(0, {});
  sim.Step();
  sim.Sense(0, &per);
  EXPECT_TRUE(per.heard.empty());
}

TEST(Simulator, ASustainedPushIsOneCollision) {
  // two robots walk into each other and keep pushing: without the push rate
  // each may topple once, with robot.collision_fall_probability, not once per
  // cycle of contact
  long long falls = 0;
  const int worlds = 300;
  SimParams params = Quiet();
  params.robot.push_fall_rate_per_s = 0;
  for (int seed = 1; seed <= worlds; ++seed) {
    Simulator sim(params, static_cast<std::uint64_t>(seed));
    sim.AddRobot(Team::kLeft, 1, {{-0.5, 0}, 0});
    sim.AddRobot(Team::kRight, 1, {{0.5, 0}, kPi});
    Percepts per;
    Command walk;
    walk.walk.vx_mps = 0.7;
    for (int i = 0; i < 150; ++i) {
      for (int r = 0; r < 2; ++r) sim.Sense(r, &per), sim.Act(r, walk);
      sim.Step();
    }
    falls += sim.truth().falls;
  }
  // they meet at full speed each: the chance grows with the closing speed
  const RobotParams& rp = params.robot;
  const double per_robot = static_cast<double>(falls) / (2.0 * worlds);
  EXPECT_NEAR(per_robot, std::min(1.0, rp.collision_fall_probability + rp.collision_fall_per_mps * 2 * rp.max_forward_mps), 0.06);
}

TEST(Simulator, AHarderBumpToppleMoreOften) {
  // one robot walking into a standing one closes at half the speed of two walking into each other
  SimParams params = Quiet();
  params.robot.push_fall_rate_per_s = 0;
  params.robot.collision_fall_probability = 0;
  params.robot.collision_fall_per_mps = 0.7;
  auto falls = [&](bool both) {
    long long n = 0;
    for (int seed = 1; seed <= 300; ++seed) {
      Simulator sim(params, static_cast<std::uint64_t>(seed));
      sim.AddRobot(Team::kLeft, 1, {{-0.5, 0}, 0});
      sim.AddRobot(Team::kRight, 1, {{0.5, 0}, kPi});
      Percepts per;
      Command walk;
      walk.walk.vx_mps = 1.0;
      for (int i = 0; i < 200; ++i) {
        for (int r = 0; r < 2; ++r) sim.Sense(r, &per), sim.Act(r, r == 0 || both ? walk : Command{});
        sim.Step();
      }
      n += sim.truth().falls;
    }
    return static_cast<double>(n) / 600.0;
  };
  const double v = params.robot.max_forward_mps;
  EXPECT_NEAR(falls(false), 0.7 * v, 0.06);
  EXPECT_NEAR(falls(true), std::min(1.0, 0.7 * 2 * v), 0.06);
}

TEST(Simulator, AKickOfOneStrengthGoesAsFarWhateverAskedAndLeansInward) {
  SimParams params = Quiet();
  params.robot.kick_min_distance_m = params.robot.kick_max_distance_m = 3.0;
  params.robot.kick_inward_rad = 0.1;
  params.robot.kick_offcentre_gain = 0;
  for (Foot foot : {Foot::kRight, Foot::kLeft}) {
    Simulator sim(params, 4);
    sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
    const RobotParams& rp = sim.params().robot;
    const double side = foot == Foot::kRight ? -1 : 1;
    const Vec2 at{(rp.kick_zone_min_x_m + rp.kick_zone_max_x_m) / 2, side * rp.kick_foot_y_m};
    sim.PlaceBall({at.x, at.y, 0.04027});
    Percepts per;
    Command kick;
    kick.kick = KickCommand{foot, 0.0, 1.0};  // asked for 1 m
    sim.Sense(0, &per);
    sim.Act(0, kick);
    for (int i = 0; i < 600; ++i) {
      sim.Step();
      sim.Sense(0, &per);
      sim.Act(0, {});
    }
    EXPECT_EQ(sim.truth().kicks, 1);
    const Vec3 b = sim.truth().ball.pos;
    const Vec2 d{b.x - at.x, b.y - at.y};
    EXPECT_NEAR(Norm(d), 3.0, 0.3);
    // towards the support foot: left for the right foot, right for the left
    EXPECT_NEAR(std::atan2(d.y, d.x), -side * 0.1, 0.02);
  }
}

TEST(Simulator, PushingGoesOnTopplesAtTheRate) {
  // no impact falls; 1 s of pushing at 1/s: each robot stays up with e^-1 for the first fall
  SimParams params = Quiet();
  params.robot.collision_fall_probability = 0;
  params.robot.collision_fall_per_mps = 0;
  params.robot.push_fall_rate_per_s = 1.0;
  params.robot.max_forward_mps = 0.7;
  params.robot.accel_mps2 = 0.8;
  int up = 0;
  const int worlds = 300;
  for (int seed = 1; seed <= worlds; ++seed) {
    Simulator sim(params, static_cast<std::uint64_t>(seed));
    sim.AddRobot(Team::kLeft, 1, {{-0.099, 0}, 0});  // touching
    sim.AddRobot(Team::kRight, 1, {{0.099, 0}, kPi});
    Percepts per;
    Command walk;
    walk.walk.vx_mps = 0.7;
    // the closing speed passes 0.3 m/s after 10 cycles (0.8 m/s^2 each); then 50 cycles = 1 s of pushing
    for (int i = 0; i < 60; ++i) {
      for (int r = 0; r < 2; ++r) sim.Sense(r, &per), sim.Act(r, walk);
      sim.Step();
    }
    if (sim.truth().falls == 0) ++up;
  }
  // both stand after 1 s of pushing with probability e^-2
  EXPECT_NEAR(static_cast<double>(up) / worlds, std::exp(-2.0), 0.07);
}

// Walking falls: at full speed a robot stays up for 1 s with e^-rate; at
// half the speed with e^-(rate/2); standing it never falls; without the
// form (rate 0) the world is the one it was.
TEST(Simulator, AWalkingRobotFallsInProportionToItsEffort) {
  SimParams params = Quiet();
  params.robot.walk_fall_rate_per_s = 0.5;
  params.robot.accel_mps2 = 100;  // at the commanded speed at once
  auto up_after_1s = [&](double vx) {
    int up = 0;
    const int worlds = 400;
    for (int seed = 1; seed <= worlds; ++seed) {
      Simulator sim(params, static_cast<std::uint64_t>(seed));
      sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
      Percepts per;
      Command c;
      c.walk.vx_mps = vx;
      for (int i = 0; i < 50; ++i) {
        sim.Sense(0, &per), sim.Act(0, c);
        sim.Step();
      }
      if (sim.truth().falls == 0) ++up;
    }
    return static_cast<double>(up) / worlds;
  };
  EXPECT_NEAR(up_after_1s(params.robot.max_forward_mps), std::exp(-0.5), 0.06);
  EXPECT_NEAR(up_after_1s(0.5 * params.robot.max_forward_mps), std::exp(-0.25), 0.06);
  EXPECT_EQ(up_after_1s(0), 1.0);
}

// Robot 0 kicks once with the right foot (`command` is every cycle's command besides, e.g. a neck
// speed), then the world steps on, `cycles` cycles in all; after each step `each` gets that cycle's
// percepts and stops the run by returning false.
void KickThenStep(Simulator& sim, int cycles, const std::function<bool(const Percepts&)>& each = {}, Command command = {}) {
  Percepts per;
  command.kick = KickCommand{Foot::kRight, 0.0, 3.0};
  for (int i = 0; i < cycles; ++i) {
    sim.Sense(0, &per);
    sim.Act(0, command);
    command.kick.reset();
    sim.Step();
    if (each && !each(per)) return;
  }
}

// A fall's get-up leaves the body elsewhere, turned (robot.fall_shift_sd_m,
// robot.fall_turn_sd_rad): the kicker toppled by its kick moves by the sd
// in x and y and turns by its sd; without the form it stays where it fell.
// Where a robot kicking from `start` stands once the get-up after its kick's
// fall (robot.kick_fall_probability 1) ended; until then it lies where it fell.
Pose2 PoseAfterTheKicksFall(const SimParams& params, std::uint64_t seed, Pose2 start) {
  Simulator sim(params, seed);
  sim.AddRobot(Team::kLeft, 1, start);
  KickThenStep(sim, 150, [&](const Percepts&) { return sim.truth().falls == 0; });
  EXPECT_EQ(sim.truth().falls, 1);
  Percepts per;
  const Pose2 fell = sim.truth().robots[0].state.pose;
  // lying where it fell until the get-up's rise, which carries it evenly to where it ends
  const double rise_s = 0.4 * params.robot.getup_time_s;
  double largest_step = 0;
  for (int i = 0; i < 400 && sim.truth().robots[0].state.fallen_timer >= 0; ++i) {
    const RobotState& st = sim.truth().robots[0].state;
    if (GetUpRise(st, params.robot) == 0) EXPECT_EQ(st.pose.p.x, fell.p.x) << i;
    const bool last = st.fallen_timer + params.timing.cycle_s >= DownTime(st, params.robot);
    if (!last) EXPECT_EQ(st.pose.theta, fell.theta);  // the turn comes with the end
    const Vec2 before = st.pose.p;
    sim.Sense(0, &per), sim.Act(0, Command{});
    sim.Step();
    largest_step = std::max(largest_step, Norm(sim.truth().robots[0].state.pose.p - before));
  }
  EXPECT_LT(sim.truth().robots[0].state.fallen_timer, 0);
  const Pose2 up = sim.truth().robots[0].state.pose;
  EXPECT_LE(largest_step, Norm(up.p - fell.p) * params.timing.cycle_s / rise_s * 1.001 + 1e-12);
  return up;
}

TEST(Simulator, AFallMovesAndTurnsTheBody) {
  SimParams params = Quiet();
  params.robot.kick_fall_probability = 1.0;
  auto after_fall = [&](std::uint64_t seed) { return PoseAfterTheKicksFall(params, seed, {{1, 2}, 0.5}); };
  const Pose2 still = after_fall(1);
  EXPECT_EQ(still.p.x, 1.0);
  EXPECT_EQ(still.p.y, 2.0);
  EXPECT_EQ(still.theta, 0.5);
  params.robot.fall_shift_sd_m = 0.2;
  params.robot.fall_turn_sd_rad = 0.3;
  double sx = 0, sy = 0, st = 0;
  const int worlds = 300;
  for (int seed = 1; seed <= worlds; ++seed) {
    const Pose2 p = after_fall(static_cast<std::uint64_t>(seed));
    sx += (p.p.x - 1) * (p.p.x - 1), sy += (p.p.y - 2) * (p.p.y - 2), st += (p.theta - 0.5) * (p.theta - 0.5);
  }
  EXPECT_NEAR(std::sqrt(sx / worlds), 0.2, 0.025);
  EXPECT_NEAR(std::sqrt(sy / worlds), 0.2, 0.025);
  EXPECT_NEAR(std::sqrt(st / worlds), 0.3, 0.04);
}

// A fall backwards moves the body back along its heading
// (robot.back_fall_shift_m), in the share robot.back_fall_share of the falls;
// the others leave it where it fell.
TEST(Simulator, ABackFallMovesTheBodyBackAlongItsHeading) {
  SimParams params = Quiet();
  params.robot.kick_fall_probability = 1.0;
  params.robot.back_fall_shift_m = 0.15;
  params.robot.back_fall_share = 0.25;
  const Pose2 start{{1, 2}, 0.5};
  int back = 0, still = 0;
  const int worlds = 400;
  for (int seed = 1; seed <= worlds; ++seed) {
    const Pose2 p = PoseAfterTheKicksFall(params, static_cast<std::uint64_t>(seed), start);
    EXPECT_EQ(p.theta, start.theta);
    const Vec2 d = p.p - start.p;
    if (Norm(d) < 1e-12) {
      ++still;
      continue;
    }
    ++back;
    EXPECT_NEAR(Norm(d), 0.15, 1e-9);
    EXPECT_NEAR(Dot(d, FromPolar(1.0, start.theta)), -0.15, 1e-9);  // straight back
  }
  EXPECT_EQ(back + still, worlds);
  EXPECT_NEAR(static_cast<double>(back) / worlds, 0.25, 0.06);
}

// A kick turns the body evenly from the ball's contact to the kick's end, and the odometry
// reports the whole turn on the first cycle the walk runs again.
TEST(Simulator, AKickTurnsTheBodyAfterTheContactAndOdometryReportsItAfter) {
  SimParams params = Quiet();
  params.robot.kick_turn_sd_rad = 0.3;
  const RobotParams& rp = params.robot;
  int turned = 0;
  double sq = 0;
  const int worlds = 200;
  for (int seed = 1; seed <= worlds; ++seed) {
    Simulator sim(params, static_cast<std::uint64_t>(seed));
    sim.AddRobot(Team::kLeft, 1, {{1, 2}, 0.5});
    sim.PlaceBall({1 + 0.2 * std::cos(0.5), 2 + 0.2 * std::sin(0.5), 0.04027});
    Percepts per;
    Command kick;
    kick.kick = KickCommand{Foot::kRight, 0.0, 3.0};
    double before_contact = 0, reported = 0;
    bool busy_seen = false;
    for (int i = 0; i < 250; ++i) {
      sim.Sense(0, &per);
      if (per.motion_busy) busy_seen = true;
      reported += per.odometry.dtheta_rad;
      // no turn before the contact; odometry silent while the kick runs
      const RobotState& s = sim.truth().robots[0].state;
      if (s.kick_timer >= 0 && s.kick_timer < rp.kick_contact_s) before_contact = std::max(before_contact, std::abs(s.pose.theta - 0.5));
      if (per.motion_busy) {
        EXPECT_EQ(per.odometry.dtheta_rad, 0.0);
      }
      sim.Act(0, kick);
      kick.kick.reset();
      sim.Step();
    }
    ASSERT_TRUE(busy_seen);
    EXPECT_EQ(before_contact, 0.0);
    const double turn = NormalizeAngle(sim.truth().robots[0].state.pose.theta - 0.5);
    EXPECT_NEAR(reported, turn, 1e-9) << seed;
    if (std::abs(turn) > 1e-6) ++turned;
    sq += turn * turn;
  }
  EXPECT_EQ(turned, worlds);
  EXPECT_NEAR(std::sqrt(sq / worlds), 0.3, 0.04);
}

// A toppling kick falls robot.kick_fall_after_contact_s after the ball's contact.
TEST(Simulator, ATopplingKickFallsAfterTheContact) {
  SimParams params = Quiet();
  params.robot.kick_fall_probability = 1.0;
  params.robot.kick_fall_after_contact_s = 0.5;
  params.robot.kick_fall_leaves_ball = false;  // the contact counted as a kick, to time the fall from
  Simulator sim(params, 3);
  sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
  sim.PlaceBall({0.2, -0.045, 0.04027});
  double fell_at = -1, kicked_at = -1;
  KickThenStep(sim, 200, [&](const Percepts&) {
    if (kicked_at < 0 && sim.truth().kicks > 0) kicked_at = sim.truth().time_s;
    if (sim.truth().falls > 0) fell_at = sim.truth().time_s;
    return fell_at < 0;
  });
  ASSERT_GE(kicked_at, 0);
  ASSERT_GE(fell_at, 0);
  EXPECT_NEAR(fell_at - kicked_at, 0.5, 0.021);
  params.robot.kick_fall_after_contact_s = params.robot.kick_duration_s;  // past the kick's end: refused
  EXPECT_FALSE(params.robot.Validate().ok());
}

// A toppling kick leaves the ball where it is (robot.kick_fall_leaves_ball); without the form the
// ball goes off as from any kick.
TEST(Simulator, ATopplingKickLeavesTheBall) {
  auto after = [](bool leaves) {
    SimParams params = Quiet();
    params.robot.kick_fall_probability = 1.0;
    params.robot.kick_fall_leaves_ball = leaves;
    Simulator sim(params, 3);
    sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
    sim.PlaceBall({0.2, -0.045, 0.04027});
    KickThenStep(sim, 200);
    EXPECT_EQ(sim.truth().falls, 1);
    return sim.truth();
  };
  const WorldTruth left = after(true);
  EXPECT_EQ(left.kicks, 0);
  EXPECT_EQ(left.kick_misses, 1);
  EXPECT_NEAR(left.ball.pos.x, 0.2, 1e-9);
  const WorldTruth kicked = after(false);
  EXPECT_EQ(kicked.kicks, 1);
  EXPECT_GT(kicked.ball.pos.x, 2.0);
}

// Down, the camera works from the lying torso (robot.lying_vision): frames come, the IMU estimate
// reports the torso's lying pitch, and the ball is seen from the lying head, not from where an
// upright camera would be. The percept's fallen clears before the get-up ends, the motion still busy
// (robot.getup_busy_tail_s). Without the form the robot is blind while down; a failed first get-up
// keeps it down longer.
TEST(Simulator, ADownRobotSeesFromItsLyingTorso) {
  auto down = [](bool lying_vision, double retry_probability = 0) {
    SimParams params = Toppling();
    params.robot.getup_retry_probability = retry_probability;
    params.robot.back_fall_share = 1.0;  // on its back
    params.robot.lying_torso_side_sd_m = 0;
    params.robot.lying_turn_sd_rad = 0;
    params.robot.lying_vision = lying_vision;
    params.robot.back_getup_phases = false;  // lying still until the rise (the phases: below)
    Simulator sim(params, 5);
    sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
    sim.PlaceBall({0.2, -0.045, 0.04027});
    struct Seen {
      int frames_down = 0, fallen = 0, busy_not_fallen = 0;
      double pitch = 0, ball_distance = -1;
    } seen;
    Command look_down;
    look_down.neck_pitch_speed_rps = -1;  // looking down as far as the neck goes, as the agents do
    KickThenStep(sim, 800, [&](const Percepts& per) {
      if (per.fallen) {
        ++seen.fallen;
        if (per.has_vision) ++seen.frames_down;
        if (seen.fallen == 10) seen.pitch = per.torso.pitch_rad;
        if (per.vision.ball && seen.ball_distance < 0 && seen.fallen > 10) seen.ball_distance = per.vision.ball->distance_m;
      } else if (per.motion_busy && seen.fallen > 0) {
        ++seen.busy_not_fallen;
      }
      return true;
    }, look_down);
    EXPECT_EQ(sim.truth().falls, 1);
    return seen;
  };
  const RobotParams rp;
  const auto seen = down(true);
  const double cycle_s = SimParams{}.timing.cycle_s;
  EXPECT_NEAR(seen.fallen * cycle_s, rp.getup_time_s - rp.getup_busy_tail_s, 2 * cycle_s);
  EXPECT_NEAR(seen.busy_not_fallen * cycle_s, rp.getup_busy_tail_s, 2 * cycle_s);
  EXPECT_NEAR(seen.frames_down, seen.fallen / 3, 1);
  EXPECT_NEAR(seen.pitch, rp.lying_pitch_back_rad, 0.02);
  // the ball at the feet, seen from the head lying behind the torso, itself lying behind the feet
  ASSERT_GT(seen.ball_distance, 0);
  EXPECT_GT(seen.ball_distance, rp.lying_torso_offset_m + 0.2);
  const auto blind = down(false);
  EXPECT_EQ(blind.frames_down, 0);
  // a failed first get-up (robot.getup_retry_probability) keeps it down robot.getup_retry_s longer
  const auto retried = down(true, 1.0);
  EXPECT_NEAR(retried.fallen * cycle_s, rp.getup_time_s + rp.getup_retry_s - rp.getup_busy_tail_s, 2 * cycle_s);
}

// With robot.back_getup_phases a back fall's torso goes through the real back get-up's phases:
// it sits up, is thrown down flat again, snaps onto its feet leaning forward and rises, its place
// coming in from where it lay to over the feet; the fall's camera follows it.
TEST(Simulator, ABackFallsTorsoGoesThroughTheRealGetUpsPhases) {
  SimParams params = Toppling();
  params.robot.back_fall_share = 1.0;
  params.robot.lying_torso_side_sd_m = 0;
  params.robot.lying_turn_sd_rad = 0;
  params.robot.getup_retry_probability = 0;
  Simulator sim(params, 5);
  sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
  sim.PlaceBall({0.2, -0.045, 0.04027});
  std::vector<double> pitch, height, along;
  Percepts per;
  Command c;
  c.kick = KickCommand{Foot::kRight, 0.0, 3.0};
  for (int i = 0; i < 600; ++i) {
    sim.Sense(0, &per);
    const RobotState& st = sim.truth().robots[0].state;
    if (st.fallen_timer >= 0) {
      EXPECT_NEAR(per.torso.pitch_rad, st.sway.pitch_rad, 0.02);  // the IMU reports it, with its small error
      pitch.push_back(st.sway.pitch_rad);
      height.push_back(TorsoHeight(st, params.robot, params.camera.torso_height_m));
      along.push_back(ToLocal(st.pose, TorsoPose(st, params.robot).p).x);
    }
    sim.Act(0, c);
    c.kick.reset();
    sim.Step();
  }
  ASSERT_GT(pitch.size(), 100u);
  EXPECT_EQ(sim.truth().falls, 1);
  // flat on its back, then sitting up (about -48 deg), flat again (-92), then leaning forward on its feet
  const auto lowest = [](const std::vector<double>& v, std::size_t from, std::size_t to) {
    return *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(from), v.begin() + static_cast<std::ptrdiff_t>(to));
  };
  const auto highest = [](const std::vector<double>& v, std::size_t from, std::size_t to) {
    return *std::max_element(v.begin() + static_cast<std::ptrdiff_t>(from), v.begin() + static_cast<std::ptrdiff_t>(to));
  };
  // the cycle `t_s` into the phases, which end with the down time, 3.04 s after they begin
  const std::size_t n = pitch.size();
  const auto at = [&](double t_s) {
    return static_cast<std::size_t>(std::lround((params.robot.getup_time_s - 3.04 + t_s) / params.timing.cycle_s));
  };
  EXPECT_NEAR(pitch[1], -89.3 * kDegToRad, 1e-9);  // [0]: the cycle it toppled, its sway still upright's
  const std::size_t c06 = at(0.62), c10 = at(1.06), c17 = at(1.75);
  EXPECT_GT(highest(pitch, c06 - 5, c06 + 5), -50 * kDegToRad);
  EXPECT_LT(lowest(pitch, c10 - 3, c10 + 3), -90 * kDegToRad);
  EXPECT_GT(highest(pitch, c17 - 3, c17 + 3), 15 * kDegToRad);
  EXPECT_NEAR(height[1], 0.060, 1e-9);
  EXPECT_GT(highest(height, c06 - 5, c06 + 5), 0.12);
  // the torso lies behind the feet and comes in over them; standing at the end
  EXPECT_LT(along[0], -0.3);
  EXPECT_LT(lowest(along, c10 - 3, c10 + 3), along[0]);  // thrown down further back
  EXPECT_NEAR(along[n - 1], 0.0, 0.01);
  EXPECT_NEAR(height[n - 1], params.camera.torso_height_m, 0.01);
  EXPECT_NEAR(pitch[n - 1], 0.0, 1e-9);
  // continuous: no jump between cycles once down
  for (std::size_t i = 2; i < n; ++i) {
    EXPECT_LT(std::abs(pitch[i] - pitch[i - 1]), 0.2) << i;
    EXPECT_LT(std::abs(along[i] - along[i - 1]), 0.03) << i;
  }
}

// Down, the percept gives the torso's height (the live legs' kinematics) once the get-up's rise
// has the feet under it, and through the get-up's busy tail after the fallen flag clears.
TEST(Simulator, DownTheLegsTellTheTorsoHeightOnceTheRiseHasTheFeetUnderItThroughTheTail) {
  SimParams params = Toppling();
  Simulator sim(params, 3);
  sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
  sim.PlaceBall({0.16, -params.robot.kick_foot_y_m, 0.04027});
  Percepts per;
  Command c;
  c.kick = KickCommand{Foot::kRight, 0.0, 3.0};
  int lying = 0, rising = 0, tail = 0;
  for (int i = 0; i < 600; ++i) {
    sim.Sense(0, &per);
    const RobotState& st = sim.truth().robots[0].state;
    if (st.fallen_timer < 0) {
      EXPECT_LT(per.torso_height_m, 0) << i;
    } else if (GetUpRise(st, params.robot) > 0) {
      if (!per.fallen) ++tail;  // the get-up's busy tail: on its feet still
      ++rising;
      EXPECT_NEAR(per.torso_height_m, TorsoHeight(st, params.robot, params.camera.torso_height_m), 1e-12) << i;
      EXPECT_GT(per.torso_height_m, params.robot.lying_height_back_m - 1e-9);
    } else {
      ++lying;
      EXPECT_LT(per.torso_height_m, 0) << i;
    }
    sim.Act(0, c);
    c.kick.reset();
    sim.Step();
  }
  EXPECT_EQ(sim.truth().falls, 1);
  EXPECT_GT(lying, 20);
  EXPECT_GT(rising, 10);
  EXPECT_GT(tail, 10);
}

TEST(Simulator, AToppledKickersTorsoLiesFromOverItsSupportFoot) {
  // the lying torso across the walking frame's heading, a cycle after the fall
  auto lying_across = [](Foot foot, double shift) {
    SimParams params = Toppling();
    params.robot.lying_turn_sd_rad = 0;
    params.robot.lying_torso_side_sd_m = 0;
    params.robot.topple_torso_shift_m = shift;
    params.robot.topple_torso_along_sd_m = 0;
    params.robot.topple_torso_across_sd_m = 0;
    Simulator sim(params, 5);
    sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
    const double foot_y = foot == Foot::kLeft ? params.robot.kick_foot_y_m : -params.robot.kick_foot_y_m;
    sim.PlaceBall({0.2, foot_y, 0.04027});
    Command c;
    c.kick = KickCommand{foot, 0.0, 3.0};
    for (int i = 0; i < 400; ++i) {
      sim.Act(0, c);
      c.kick.reset();
      sim.Step();
      const RobotState& st = sim.truth().robots[0].state;
      if (st.fallen_timer > 0) return ToLocal(st.pose, TorsoPose(st, params.robot).p).y;
    }
    ADD_FAILURE() << "no fall";
    return 0.0;
  };
  // a right-footed kick leans over the left foot (+y), a left-footed one over the right
  EXPECT_NEAR(lying_across(Foot::kRight, 0.1), 0.1, 1e-3);
  EXPECT_NEAR(lying_across(Foot::kLeft, 0.1), -0.1, 1e-3);
  EXPECT_NEAR(lying_across(Foot::kRight, 0.0), 0.0, 1e-9);
}

// With robot.getup_at_topple, a toppled kicker stands up where its torso began to fall: over the
// support foot's side, and with robot.back_fall_shift_m behind that after a back fall.
TEST(Simulator, AToppledKickerGetsUpWhereItsTorsoBeganToFall) {
  auto stood = [](Foot foot, bool at_topple, double back_shift) {
    SimParams params = Toppling();
    params.robot.topple_torso_shift_m = 0.1;
    params.robot.topple_torso_along_sd_m = 0;
    params.robot.topple_torso_across_sd_m = 0;
    params.robot.getup_at_topple = at_topple;
    params.robot.back_fall_shift_m = back_shift;
    params.robot.back_fall_share = 1;
    const Pose2 start{{1, 2}, 0.5};
    Simulator sim(params, 5);
    sim.AddRobot(Team::kLeft, 1, start);
    const double foot_y = foot == Foot::kLeft ? params.robot.kick_foot_y_m : -params.robot.kick_foot_y_m;
    sim.PlaceBall({1 + 0.2 * std::cos(0.5) - foot_y * std::sin(0.5), 2 + 0.2 * std::sin(0.5) + foot_y * std::cos(0.5), 0.04027});
    Command c;
    c.kick = KickCommand{foot, 0.0, 3.0};
    bool fell = false;
    for (int i = 0; i < 600; ++i) {
      sim.Act(0, c);
      c.kick.reset();
      sim.Step();
      const RobotState& st = sim.truth().robots[0].state;
      if (st.fallen_timer >= 0) fell = true;
      if (fell && !MotionBusy(st)) return ToLocal(start, st.pose.p);
    }
    ADD_FAILURE() << "no get-up";
    return Vec2{};
  };
  const Vec2 right = stood(Foot::kRight, true, 0), left = stood(Foot::kLeft, true, 0);
  EXPECT_NEAR(right.y, 0.1, 1e-6);  // over the left foot
  EXPECT_NEAR(left.y, -0.1, 1e-6);
  EXPECT_NEAR(right.x, 0.0, 1e-6);
  const Vec2 off = stood(Foot::kRight, false, 0);
  EXPECT_NEAR(off.x, 0.0, 1e-9);
  EXPECT_NEAR(off.y, 0.0, 1e-9);
  const Vec2 back = stood(Foot::kRight, true, 0.15);
  EXPECT_NEAR(back.x, -0.15, 1e-6);
  EXPECT_NEAR(back.y, 0.1, 1e-6);
}

// With robot.imu_sees_unreported_turn, the IMU estimate's yaw is what odometry has not reported
// of the torso's turn: a kick's turn (a stumble's, robot.kick_big_turn_*) and, down, the lying
// torso's (robot.lying_turn_sd_rad). The heading summed from odometry plus the yaw's share from
// the form is the torso's true heading every cycle; without the form the yaw lacks the turn.
TEST(Simulator, TheImuSeesTheTurnOdometryHasNotReported) {
  for (bool topples : {false, true}) {
    struct Run {
      std::vector<double> yaw, unreported;
    };
    auto run = [topples](bool sees) {
      SimParams params = Quiet();
      params.robot.kick_big_turn_probability = 1;
      params.robot.kick_big_turn_sd_rad = 0.5;
      if (topples) {
        params.robot.kick_fall_probability = 1;
        params.robot.kick_fall_after_contact_s = 0;
        params.robot.lying_turn_sd_rad = 0.8;
      }
      params.robot.imu_sees_unreported_turn = sees;
      Simulator sim(params, 7);
      sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
      sim.PlaceBall({0.16, -params.robot.kick_foot_y_m, 0.04027});
      Run r;
      Percepts per;
      Command c;
      c.kick = KickCommand{Foot::kRight, 0.0, 3.0};
      double odometry_heading = 0;
      for (int i = 0; i < 400; ++i) {
        sim.Sense(0, &per);
        odometry_heading += per.odometry.dtheta_rad;
        const double torso_heading = TorsoPose(sim.truth().robots[0].state, params.robot).theta;
        r.yaw.push_back(per.torso.yaw_rad);
        r.unreported.push_back(NormalizeAngle(torso_heading - odometry_heading));
        sim.Act(0, c);
        c.kick.reset();
        sim.Step();
      }
      EXPECT_EQ(sim.truth().kicks + sim.truth().kick_misses, 1);
      EXPECT_EQ(sim.truth().falls, topples ? 1 : 0);
      return r;
    };
    const Run on = run(true), off = run(false);
    double largest = 0;
    for (std::size_t i = 0; i < on.yaw.size(); ++i) {
      EXPECT_NEAR(on.yaw[i] - off.yaw[i], on.unreported[i], 1e-9) << "cycle " << i << (topples ? ", toppled" : "");
      largest = std::max(largest, std::abs(on.unreported[i]));
    }
    EXPECT_GT(largest, 0.1) << (topples ? "toppled" : "upright");
    // the walk resumed: odometry has reported the kick's turn
    EXPECT_NEAR(on.unreported.back(), 0.0, 1e-9);
  }
}

TEST(Simulator, SameSeedSameWorld) {
  auto run = [](std::uint64_t seed) {
    Simulator sim(SimParams{}, seed);
    sim.AddRobot(Team::kLeft, 1, {{0, 0}, 0});
    sim.PlaceBall({1, 0, 0.04027}, {1, 0.5, 0});
    Percepts per;
    Command c;
    c.walk = {0.5, 0.1, 0.4};
    double acc = 0;
    for (int i = 0; i < 300; ++i) {
      sim.Sense(0, &per);
      if (per.vision.ball) acc += per.vision.ball->distance_m;
      sim.Act(0, c);
      sim.Step();
    }
    const auto& t = sim.truth();
    return std::vector<double>{t.robots[0].state.pose.p.x, t.robots[0].state.pose.p.y, t.ball.pos.x, acc};
  };
  EXPECT_EQ(run(11), run(11));
  EXPECT_NE(run(11), run(12));
}

TEST(Simulator, ParamsValidateAndDescribeEveryField) {
  SimParams p;
  EXPECT_TRUE(p.Validate().ok());
  ParamRegistry r;
  Describe(p, r);
  for (const auto& e : r.entries()) {
    EXPECT_FALSE(e.unit.empty()) << e.key;
    EXPECT_FALSE(e.source.empty()) << e.key;
    EXPECT_FALSE(e.help.empty()) << e.key;
  }
  p.robot.kick_contact_s = 5;
  EXPECT_FALSE(p.Validate().ok());
}


// A robot walking into another off-centre slides round it without contact
// friction and is held by it with friction 1 (SimSpark's contacts: mu =
// dInfinity): the tangential motion while touching is stopped.
TEST(Simulator, ContactFrictionStopsRobotsSlidingPastEachOther) {
  auto lateral_after_contact = [](double friction) {
    SimParams params = Quiet();
    params.robot.collision_fall_probability = 0;
    params.robot.push_fall_rate_per_s = 0;
    params.robot.contact_friction = friction;
    Simulator sim(params, 7);
    sim.AddRobot(Team::kLeft, 1, {{-0.5, 0.05}, 0});  // walks +x, 5 cm off the other's centre
    sim.AddRobot(Team::kRight, 1, {{0.0, 0.0}, kPi});  // stands
    Percepts per;
    Command walk, stand;
    walk.walk.vx_mps = 0.7;
    for (int i = 0; i < 150; ++i) {
      sim.Sense(0, &per), sim.Act(0, walk);
      sim.Sense(1, &per), sim.Act(1, stand);
      sim.Step();
    }
    // where the walker is relative to the other robot
    return sim.truth().robots[0].state.pose.p - sim.truth().robots[1].state.pose.p;
  };
  const Vec2 slides = lateral_after_contact(0.0), sticks = lateral_after_contact(1.0);
  // frictionless: it has slid round and past the other robot
  EXPECT_GT(slides.x, 0.0);
  // with friction it is still behind it, pushing it along, barely moved sideways
  EXPECT_LT(sticks.x, -0.15);
  EXPECT_LT(std::abs(sticks.y), 0.1);
}

}  // namespace
}  // namespace ka::sim
