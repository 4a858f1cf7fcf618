#include "motion/getup.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/geometry.h"

namespace ka::motion {
namespace {

// Runs a skill from lying with `up` until it ends; the cycles it took.
int RunToEnd(Skill& s, const Eigen::Vector3d& up, bool still) {
  BodySensors b;
  b.acc_mps2 = up.normalized() * 9.81;
  b.gyro_rps = still ? Eigen::Vector3d::Zero() : Eigen::Vector3d(1, 1, 1);
  s.Start(b, {});
  BodyPose t;
  int n = 1;
  while (s.Step(b, &t) && n < 100000) ++n;
  return n;
}

TEST(GetUp, ChoosesByHowItLies) {
  const NaoModel model = *NaoModel::ForType(0);
  GetUp g(model);
  RunToEnd(g, {-1, 0, 0}, true);
  EXPECT_EQ(g.lying_at_start(), Lying::kFront);
  EXPECT_EQ(g.chosen(), GetUpFrom::kFront);
  RunToEnd(g, {1, 0, 0}, true);
  EXPECT_EQ(g.chosen(), GetUpFrom::kBack);
  RunToEnd(g, {0, -1, 0}, true);
  EXPECT_EQ(g.lying_at_start(), Lying::kLeftSide);
  EXPECT_EQ(g.chosen(), GetUpFrom::kBack);
  EXPECT_EQ(ChooseGetUp(Lying::kRightSide), GetUpFrom::kBack);
}

// Each get-up ends (Step false) within its nominal length when the body is
// still, and within its longest when it never comes to rest.
TEST(GetUp, EndsWithinItsDuration) {
  for (int type = 0; type <= 4; ++type) {
    const NaoModel model = *NaoModel::ForType(type);
    for (const Eigen::Vector3d& up : {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}) {
      GetUp g(model);
      const int quiet = RunToEnd(g, up, true);
      const double nominal = (g.chosen() == GetUpFrom::kFront ? GetUpFrontMotion() : GetUpBackMotion()).nominal_s() +
                             (g.lying_at_start() == Lying::kRightSide ? RollToBackMotion(Lying::kRightSide).nominal_s() : 0);
      EXPECT_LE(quiet * 0.02, nominal + 0.02 * 10) << "type " << type;
      GetUp h(model);
      const int shaking = RunToEnd(h, up, false);
      EXPECT_LE(shaking * 0.02, h.max_s() + 0.05) << "type " << type;
      // never at rest, a get-up that waits for rest takes longer
      if (h.max_s() > nominal + 1e-9) EXPECT_GT(shaking, quiet) << "type " << type;
      else EXPECT_EQ(shaking, quiet) << "type " << type;
    }
  }
}

TEST(GetUp, ParamsScaleTheFrames) {
  GetUpParams slow;
  slow.time_scale = 2;
  EXPECT_NEAR(GetUpFrontMotion(slow).nominal_s(), 2 * GetUpFrontMotion().nominal_s(), 1e-9);
  GetUpParams bad;
  bad.time_scale = 0;
  EXPECT_FALSE(bad.Validate().ok());
}

// The sit-up catch of the back get-up: a torso that sits up past getup.situp_pitch_deg during the
// jackknife goes on at the catch's frames; one that sits up only part way (as the get-ups that
// stand do, to about -30 deg) or stays lying plays the frames in order and ends at the stand. Either
// way every target is within its hinge's range and the motion ends within its nominal length.
TEST(GetUp, TheSitUpCatchIsTakenOnlyWhenTheTorsoSitsUpTooFar) {
  GetUpParams p;
  p.situp_catch = false;
  EXPECT_EQ(GetUpBackMotion(p).frames.size(), 5u);  // off: the motion as it was
  p.situp_catch = true;
  const KeyframeMotion m = GetUpBackMotion(p);
  ASSERT_EQ(m.frames.size(), 8u);
  for (int type = 0; type <= 4; ++type) {
    const NaoModel model = *NaoModel::ForType(type);
    // lying on the back (-90 deg), the torso sitting up at 4 rad/s from 0.2 s until `up_to` deg
    auto play = [&](double up_to_deg, int* max_frame) {
      KeyframePlayer player(model, m);
      double pitch = -std::numbers::pi / 2;
      auto sensors = [&](double rate) {
        BodySensors b;
        b.acc_mps2 = {-9.81 * std::sin(pitch), 0, 9.81 * std::cos(pitch)};
        b.gyro_rps = {0, rate, 0};
        return b;
      };
      player.Start(sensors(0), {});
      BodyPose t;
      *max_frame = 0;
      int n = 1;
      for (; n < 10000; ++n) {
        const double rate = n * 0.02 > 0.2 && pitch < up_to_deg * kDegToRad ? 4.0 : 0.0;
        pitch += rate * 0.02;
        if (!player.Step(sensors(rate), &t)) break;
        *max_frame = std::max(*max_frame, player.frame());
        for (const HingeRef& h : Hinges(model)) {
          EXPECT_GE(h.in(t), h.spec->min_rad - 1e-12) << h.spec->perceptor;
          EXPECT_LE(h.in(t), h.spec->max_rad + 1e-12) << h.spec->perceptor;
        }
      }
      EXPECT_LE(n * 0.02, m.nominal_s() + 0.021) << "type " << type;
      return player.branches();
    };
    int max_frame = 0;
    EXPECT_EQ(play(-90, &max_frame), 0) << "type " << type;  // lying still
    EXPECT_EQ(max_frame, 4);
    EXPECT_EQ(play(-30, &max_frame), 0) << "type " << type;  // part way, as the get-ups that stand
    EXPECT_EQ(max_frame, 4);
    EXPECT_EQ(play(5, &max_frame), 1) << "type " << type;  // sat up too far
    EXPECT_EQ(max_frame, kSitUpCatchFrame + 2);
  }
  // a threshold above every pitch it reaches: never
  p.situp_pitch_deg = 30;
  const KeyframeMotion high = GetUpBackMotion(p);
  KeyframePlayer player(*NaoModel::ForType(0), high);
  BodySensors b;
  b.acc_mps2 = {0, 0, 9.81};  // upright all along
  player.Start(b, {});
  BodyPose t;
  while (player.Step(b, &t)) EXPECT_LT(player.frame(), kSitUpCatchFrame);
  EXPECT_EQ(player.branches(), 0);
}

// The back get-up's tip feedback: off by its gains, on its rise frames (and the squats only with
// tip_squat); a torso tipped back holds the rise back at most tip_max_delay_s per frame.
TEST(GetUp, TheTipFeedbackActsOnTheRiseOnly) {
  GetUpParams p;
  p.tip.back_hip_kp = p.tip.fwd_hip_kp = p.tip.back_slow_per_deg = p.tip.fwd_fast_per_deg = 0;
  EXPECT_FALSE(GetUpBackMotion(p).tip.active());
  p.tip.back_slow_per_deg = 0.1;
  p.tip_squat = false;
  const KeyframeMotion m = GetUpBackMotion(p);
  ASSERT_TRUE(m.tip.active());
  int marked = 0;
  for (const KeyFrame& f : m.frames) marked += f.tip_feedback;
  EXPECT_EQ(marked, p.situp_catch ? 2 : 1);  // the stands
  EXPECT_TRUE(m.frames[4].tip_feedback);
  EXPECT_FALSE(m.frames[3].tip_feedback);    // the squat
  p.tip_squat = true;
  EXPECT_TRUE(GetUpBackMotion(p).frames[3].tip_feedback);
  EXPECT_NEAR(m.max_s(), GetUpBackMotion(GetUpParams{}).max_s() + marked * p.tip.max_delay_s, 1e-9);
  // lying still on the back it never rises past its squat's pitch: the stand's clock stops and runs
  // out at tip_max_delay_s
  KeyframePlayer player(*NaoModel::ForType(0), m);
  BodySensors b;
  b.acc_mps2 = {9.81, 0, 0};  // -90 deg: on the back
  player.Start(b, {});
  BodyPose t;
  int n = 1;
  while (player.Step(b, &t) && n < 10000) ++n;
  double main_path_s = 0;  // frames 0-4, the path without the catch
  for (int i = 0; i <= 4; ++i) main_path_s += m.frames[static_cast<std::size_t>(i)].move_s + m.frames[static_cast<std::size_t>(i)].hold_s;
  EXPECT_GT(n * 0.02, main_path_s + p.tip.max_delay_s - 0.05);
  EXPECT_LE(n * 0.02, main_path_s + p.tip.max_delay_s + 0.05);
  EXPECT_LE(n * 0.02, m.max_s() + 0.021);
}

// The roll-over's targets are within every hinge's range for every type and both sides, and the
// roll over the right side is the left's mirror image.
TEST(GetUp, TheRollOverIsWithinRangeAndMirrored) {
  const KeyframeMotion left = RollToFrontMotion(Lying::kLeftSide), right = RollToFrontMotion(Lying::kRightSide);
  ASSERT_FALSE(left.frames.empty());
  ASSERT_EQ(left.frames.size(), right.frames.size());
  bool asymmetric = false;
  for (std::size_t i = 0; i < left.frames.size(); ++i) {
    const PoseDeg &l = left.frames[i].pose, &r = right.frames[i].pose;
    EXPECT_EQ(l.left_arm.shoulder_pitch, r.right_arm.shoulder_pitch);
    EXPECT_EQ(l.left_arm.shoulder_roll, r.right_arm.shoulder_roll);
    EXPECT_EQ(l.right_leg.hip_pitch, r.left_leg.hip_pitch);
    EXPECT_EQ(l.right_leg.hip_roll, r.left_leg.hip_roll);
    EXPECT_EQ(l.left_leg.hip_yaw_pitch, l.right_leg.hip_yaw_pitch) << "the hip yaw-pitch is one joint";
    asymmetric = asymmetric || l.left_arm.shoulder_pitch != l.right_arm.shoulder_pitch || l.left_leg.hip_pitch != l.right_leg.hip_pitch;
  }
  EXPECT_TRUE(asymmetric);
  // short: with the front get-up it must fit in 4 s (it ends early once face down)
  EXPECT_LT(left.nominal_s(), 1.5);
  EXPECT_NEAR(left.nominal_s(), right.nominal_s(), 1e-12);
  for (int type = 0; type <= 4; ++type) {
    const NaoModel model = *NaoModel::ForType(type);
    for (const KeyframeMotion* m : {&left, &right})
      for (const KeyFrame& f : m->frames) {
        const BodyPose t = ToBodyPose(f.pose);
        for (const HingeRef& h : Hinges(model)) {
          EXPECT_GE(h.in(t), h.spec->min_rad - 1e-12) << "type " << type << " " << h.spec->perceptor;
          EXPECT_LE(h.in(t), h.spec->max_rad + 1e-12) << "type " << type << " " << h.spec->perceptor;
        }
      }
  }
}

// A get-up from the back with getup.back_roll_over: the roll runs first; ACC saying face down
// (from `flip_s` on) ends it and the front get-up runs; lying on the back all along, the roll plays
// to its end and the back get-up runs. Off, the back get-up runs at once.
TEST(GetUp, TheRollOverChoosesTheFrontGetUpWhenFaceDown) {
  const NaoModel model = *NaoModel::ForType(0);
  GetUpParams on;
  on.back_roll_over = true;
  const double roll_s = RollToFrontMotion(Lying::kLeftSide, on).nominal_s();
  // cycles until the roll ended (-1: it did not run) and the cycles in all; ACC on the back, slightly
  // rolled to the left (y < 0), until flip_s, then face down
  auto run = [&](double flip_s, GetUp* g, int* rolled_cycles) {
    auto sensors = [&](int n) {
      BodySensors b;
      b.acc_mps2 = n * 0.02 < flip_s ? Eigen::Vector3d(9.6, -2, 0) : Eigen::Vector3d(-9.81, 0, 0);
      return b;
    };
    g->Start(sensors(0), {});
    BodyPose t;
    int n = 1;
    *rolled_cycles = g->rolling() ? -1 : 0;
    while (g->Step(sensors(n), &t) && n < 100000) {
      if (*rolled_cycles == -1 && !g->rolling()) *rolled_cycles = n;
      ++n;
      for (const HingeRef& h : Hinges(model)) {
        EXPECT_GE(h.in(t), h.spec->min_rad - 1e-12) << h.spec->perceptor;
        EXPECT_LE(h.in(t), h.spec->max_rad + 1e-12) << h.spec->perceptor;
      }
    }
    return n;
  };
  int rolled = 0;
  GetUp g(model, on);
  // face down half way through the roll: the roll ends within a few cycles of the low-pass, then from the front
  const int n_flip = run(roll_s / 2, &g, &rolled);
  EXPECT_EQ(g.lying_at_start(), Lying::kBack);
  EXPECT_TRUE(g.rolled_over());
  EXPECT_EQ(g.chosen(), GetUpFrom::kFront);
  EXPECT_GT(rolled * 0.02, roll_s / 2);
  EXPECT_LT(rolled * 0.02, roll_s / 2 + 0.3);
  EXPECT_LE(n_flip * 0.02, roll_s / 2 + 0.3 + GetUpFrontAfterRollMotion(on).nominal_s() + 0.1);
  EXPECT_LE(n_flip * 0.02, g.max_s() + 0.05);
  // still on the back after the roll: the roll plays to its end, then from the back
  const int n_back = run(1e9, &g, &rolled);
  EXPECT_EQ(g.chosen(), GetUpFrom::kBack);
  EXPECT_NEAR(rolled * 0.02, roll_s, 0.03);
  EXPECT_LE(n_back * 0.02, roll_s + GetUpBackMotion(on).nominal_s() + 0.1);
  EXPECT_LE(n_back * 0.02, g.max_s() + 0.05);
  // face down only after the roll's end: too late, from the back
  run(roll_s + 0.2, &g, &rolled);
  EXPECT_EQ(g.chosen(), GetUpFrom::kBack);
  // off: no roll, from the back even though it lies face down a moment later
  GetUp off(model);
  run(roll_s / 2, &off, &rolled);
  EXPECT_FALSE(off.rolled_over());
  EXPECT_EQ(rolled, 0);
  EXPECT_EQ(off.chosen(), GetUpFrom::kBack);
  // the roll-over does not touch the other get-ups: face down or on a side, as without it
  GetUp front(model, on);
  RunToEnd(front, {-1, 0, 0}, true);
  EXPECT_FALSE(front.rolled_over());
  EXPECT_EQ(front.chosen(), GetUpFrom::kFront);
  RunToEnd(front, {0, 1, 0}, true);
  EXPECT_FALSE(front.rolled_over());
  EXPECT_EQ(front.chosen(), GetUpFrom::kBack);
}

// The roll goes over the side that lies lower at the start.
TEST(GetUp, TheRollOverGoesOverTheLowerSide) {
  const NaoModel model = *NaoModel::ForType(0);
  GetUpParams on;
  on.back_roll_over = true;
  for (const double y : {-2.0, 2.0}) {
    GetUp g(model, on);
    BodySensors b;
    b.acc_mps2 = {9.6, y, 0};
    g.Start(b, {});
    BodyPose t;
    ASSERT_TRUE(g.Step(b, &t));
    KeyframePlayer expected(model, RollToFrontMotion(y < 0 ? Lying::kLeftSide : Lying::kRightSide, on));
    expected.Start(b, {});
    BodyPose e;
    expected.Step(b, &e);
    for (const HingeRef& h : Hinges(model)) EXPECT_NEAR(h.in(t), h.in(e), 1e-12) << "y " << y << " " << h.spec->perceptor;
  }
  GetUpParams bad = on;
  bad.roll_over_time_scale = 0;
  EXPECT_FALSE(bad.Validate().ok());
  bad = on;
  bad.roll_over_done_deg = 120;
  EXPECT_FALSE(bad.Validate().ok());
}

}  // namespace
}  // namespace ka::motion
