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

}  // namespace
}  // namespace ka::motion
