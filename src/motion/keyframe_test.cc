#include "motion/keyframe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/geometry.h"
#include "motion/getup.h"
#include "motion/kick.h"

namespace ka::motion {
namespace {


NaoModel Model(int type = 0) { return *NaoModel::ForType(type); }

double MaxDiff(const BodyPose& a, const BodyPose& b) {
  double m = 0;
  for (std::size_t s = 0; s < 2; ++s)
    for (std::size_t j = 0; j < static_cast<std::size_t>(kNumLegJoints); ++j) m = std::max(m, std::abs(a.legs[s][j] - b.legs[s][j]));
  for (std::size_t j = 0; j < a.upper.size(); ++j) m = std::max(m, std::abs(a.upper[j] - b.upper[j]));
  return m;
}

KeyframeMotion TwoFrames() {
  KeyframeMotion m{"test", "test", {}};
  m.frames.push_back({Symmetric({.shoulder_pitch = 30}, {.hip_pitch = 40, .knee = -80, .ankle_pitch = 40}), 0.4, 0.2});
  m.frames.push_back({Symmetric({.shoulder_pitch = -90, .shoulder_roll = 20}, {.hip_pitch = 10, .knee = -20, .ankle_pitch = 10}), 0.3, 0.1});
  return m;
}

TEST(Keyframe, MirroredRollsHaveTheServersSigns) {
  PoseDeg p = Symmetric({.shoulder_roll = 30, .elbow_roll = 40}, {.hip_roll = 10, .ankle_roll = 5});
  const BodyPose b = ToBodyPose(p);
  // away from the body: the left shoulder roll > 0 (range -1..95), the right < 0 (-95..1)
  EXPECT_NEAR(b.up(kLeftShoulderRoll), 30 * kDegToRad, 1e-12);
  EXPECT_NEAR(b.up(kRightShoulderRoll), -30 * kDegToRad, 1e-12);
  // a bent elbow: left < 0 (range -90..1), right > 0
  EXPECT_LT(b.up(kLeftElbowRoll), 0);
  EXPECT_GT(b.up(kRightElbowRoll), 0);
  EXPECT_NEAR(b.leg(Side::kLeft, kHipRoll), -b.leg(Side::kRight, kHipRoll), 1e-12);
  EXPECT_GT(b.leg(Side::kLeft, kHipRoll), 0);
}

// Each frame's pose is reached at the end of its move and held; the targets
// never jump between cycles.
TEST(Keyframe, ReachesEachFrameAtItsTimeAndIsContinuous) {
  const NaoModel model = Model();
  KeyframePlayer player(model, TwoFrames());
  BodySensors s;
  s.joints = ToBodyPose(StandPose());
  player.Start(s, s.joints);
  const BodyPose f0 = ClampToRanges(ToBodyPose(TwoFrames().frames[0].pose), model);
  const BodyPose f1 = ClampToRanges(ToBodyPose(TwoFrames().frames[1].pose), model);
  BodyPose prev = s.joints, t;
  int cycles = 0;
  bool running = true;
  while (running && cycles < 1000) {
    running = player.Step(s, &t);
    ++cycles;
    // continuous: at most the largest change (the shoulder's 120 deg in 0.3 s) at the (1 - cos)/2 blend's peak rate pi/2
    EXPECT_LT(MaxDiff(prev, t), std::numbers::pi / 2 * (120 * kDegToRad) / 0.3 * 0.02 + 1e-9) << "cycle " << cycles;
    prev = t;
    if (cycles == 20) {
      EXPECT_LT(MaxDiff(t, f0), 1e-9) << "frame 0 reached at 0.4 s";
    }
    if (cycles == 30) {
      EXPECT_LT(MaxDiff(t, f0), 1e-9) << "frame 0 held to 0.6 s";
    }
    if (cycles == 45) {
      EXPECT_LT(MaxDiff(t, f1), 1e-9) << "frame 1 reached at 0.9 s";
    }
    if (cycles == 10) {
      EXPECT_GT(MaxDiff(t, f0), 0.1) << "half way, not there yet";
    }
  }
  // ends after its nominal 1.0 s: 50 cycles, the last one returning false with the final pose
  EXPECT_EQ(cycles, 50);
  EXPECT_LT(MaxDiff(t, f1), 1e-12);
  EXPECT_FALSE(player.Step(s, &t));
  EXPECT_NEAR(TwoFrames().nominal_s(), 1.0, 1e-12);
}

TEST(Keyframe, AtMatchesStepAndStartsFromTheBody) {
  const NaoModel model = Model();
  KeyframePlayer player(model, TwoFrames());
  BodySensors s;
  s.joints = ToBodyPose(StandPose());
  player.Start(s, {});
  EXPECT_LT(MaxDiff(player.At(0), s.joints), 1e-12);
  BodyPose t;
  for (int k = 1; k <= 37; ++k) player.Step(s, &t);
  EXPECT_LT(MaxDiff(player.At(37 * 0.02), t), 1e-9);
}

// A wait for rest holds the pose until the gyro is quiet, at most wait_stable_max_s.
TEST(Keyframe, WaitsForRestAtMostItsLimit) {
  const NaoModel model = Model();
  KeyframeMotion m{"wait", "test", {}};
  m.frames.push_back({StandPose(), 0.1, 0.0, 0.5});
  m.frames.push_back({StandPose(), 0.1, 0.0});
  BodySensors shaking, still;
  shaking.gyro_rps = {1.0, 0, 0};
  BodyPose t;
  KeyframePlayer a(model, m);
  a.Start(shaking, {});
  int n = 0;
  while (a.Step(shaking, &t) && n < 1000) ++n;
  EXPECT_NEAR((n + 1) * 0.02, m.max_s() + 0.02, 0.021);  // the wait ran out
  KeyframePlayer b(model, m);
  b.Start(still, {});
  n = 0;
  while (b.Step(still, &t) && n < 1000) ++n;
  EXPECT_LE((n + 1) * 0.02, m.nominal_s() + 0.02 * (m.stable_cycles + 2));
}

// The ankle balance: a body standing on its toes (the torso pitched forward
// more than the legs' chain gives on flat feet) has both ankle targets
// raised by the gain times the feet's pitch, on its heels lowered; nothing
// with a foot off the ground, on a frame not marked, or at zero gains.
TEST(Keyframe, TheBalanceTurnsTheAnklesAgainstTheFeetsPitch) {
  const NaoModel model = Model();
  KeyframeMotion m{"balance", "test", {}};
  m.frames.push_back({StandPose(), 0.2, 1.0});
  m.frames.back().balance = true;
  m.frames.push_back({StandPose(), 0.2, 1.0});  // not balanced
  m.balance = {.kp = 0.5, .kd_s = 0, .max_deg = 25};
  const BodyPose plain = ClampToRanges(ToBodyPose(StandPose()), model);
  auto ankle_after = [&](const KeyframeMotion& motion, double pitch_deg, bool both_feet, int cycles) {
    KeyframePlayer player(model, motion);
    BodySensors s;
    s.joints = ToBodyPose(StandPose());  // chain 20 - 40 + 20 = 0: flat feet under an upright torso
    s.acc_mps2 = {-9.81 * std::sin(pitch_deg * kDegToRad), 0, 9.81 * std::cos(pitch_deg * kDegToRad)};
    s.foot_contact = {true, both_feet};
    player.Start(s, s.joints);
    BodyPose t;
    for (int k = 0; k < cycles; ++k) player.Step(s, &t);
    EXPECT_NEAR(t.leg(Side::kLeft, kAnklePitch), t.leg(Side::kRight, kAnklePitch), 1e-12);
    return t.leg(Side::kLeft, kAnklePitch) - plain.leg(Side::kLeft, kAnklePitch);
  };
  EXPECT_NEAR(ankle_after(m, 10, true, 20), 0.5 * 10 * kDegToRad, 1e-6);   // on the toes: toes up
  EXPECT_NEAR(ankle_after(m, -8, true, 20), -0.5 * 8 * kDegToRad, 1e-6);   // on the heels: toes down
  EXPECT_NEAR(ankle_after(m, 10, false, 20), 0, 1e-12);               // a foot in the air
  EXPECT_NEAR(ankle_after(m, 10, true, 70), 0, 1e-12);                // the second frame is not balanced
  m.balance.max_deg = 2;
  EXPECT_NEAR(ankle_after(m, 10, true, 20), 2 * kDegToRad, 1e-6);          // at most max_deg
  m.balance.kp = 0;
  EXPECT_NEAR(ankle_after(m, 10, true, 20), 0, 1e-12);
}

// The body's sensors for a torso pitched `pitch` (> 0 forward) and turning at `rate` about its y
// axis: gravity's reaction as ACC reads it, the rate as the gyro does.
BodySensors Pitched(double pitch_rad, double rate_rps = 0) {
  BodySensors s;
  s.acc_mps2 = {-9.81 * std::sin(pitch_rad), 0, 9.81 * std::cos(pitch_rad)};
  s.gyro_rps = {0, rate_rps, 0};
  return s;
}

// A wait for a pitch holds the frame's pose until the torso's estimate is below the limit, at
// most wait_pitch_max_s; a torso already below goes on at the frame's nominal end.
TEST(Keyframe, WaitsForAPitchAtMostItsLimit) {
  const NaoModel model = Model();
  KeyframeMotion m{"pitch wait", "test", {}};
  m.frames.push_back({StandPose(), 0.1, 0.1});
  m.frames.back().wait_pitch_max_s = 0.4;
  m.frames.back().wait_pitch_below_rad = -60 * kDegToRad;
  m.frames.push_back({StandPose(), 0.1, 0.0});
  EXPECT_NEAR(m.max_s(), m.nominal_s() + 0.4, 1e-12);
  auto cycles = [&](double pitch_deg) {
    KeyframePlayer p(model, m);
    const BodySensors s = Pitched(pitch_deg * kDegToRad);
    p.Start(s, {});
    BodyPose t;
    int n = 1;
    while (p.Step(s, &t) && n < 1000) ++n;
    return n;
  };
  const int lying_back = cycles(-80), sitting = cycles(0);
  EXPECT_LE(lying_back * 0.02, m.nominal_s() + 0.021);
  EXPECT_NEAR(sitting * 0.02, m.max_s() + 0.02, 0.021);  // the wait ran out
}

// A branch: while a frame with one plays, a torso pitched past its limit sends the motion on to
// the later frame it names, reached from the targets of that moment; below the limit the motion
// plays its frames in order and ends at the frame marked `ends`.
TEST(Keyframe, BranchesOnlyWhenThePitchPassesItsLimit) {
  const NaoModel model = Model();
  const PoseDeg a = Symmetric({.shoulder_pitch = 30}, {.hip_pitch = 40, .knee = -80, .ankle_pitch = 40});
  const PoseDeg b = Symmetric({.shoulder_pitch = -90}, {.hip_pitch = 10, .knee = -20, .ankle_pitch = 10});
  const PoseDeg c = Symmetric({.shoulder_pitch = 0}, {.hip_pitch = 60, .knee = -100, .ankle_pitch = 40});
  KeyframeMotion m{"branch", "test", {}};
  m.frames.push_back({a, 0.4, 0.2});
  m.frames.back().branch_to = 2;
  m.frames.back().branch_pitch_above_rad = 20 * kDegToRad;
  m.frames.push_back({b, 0.3, 0.1});
  m.frames.back().ends = true;
  m.frames.push_back({c, 0.3, 0.1});
  // the torso rises from 0 at 1 rad/s (57 deg/s) after `rise_at` s; never when negative
  auto play = [&](double rise_at, BodyPose* last, int* max_frame, double* pitch_at_branch) {
    KeyframePlayer p(model, m);
    double pitch = 0;
    p.Start(Pitched(pitch), {});
    int n = 1;
    *max_frame = 0;
    *pitch_at_branch = 0;
    for (; n < 1000; ++n) {
      const double rate = rise_at >= 0 && n * 0.02 > rise_at ? 1.0 : 0.0;
      pitch += rate * 0.02;
      const int before = p.branches();
      const bool running = p.Step(Pitched(pitch, rate), last);
      if (p.branches() > before) *pitch_at_branch = p.torso_pitch_rad();
      if (!running) break;
      *max_frame = std::max(*max_frame, p.frame());
    }
    EXPECT_LE(n * 0.02, m.nominal_s() + 0.021);
    return p.branches();
  };
  BodyPose last;
  int max_frame = 0;
  double at = 0;
  EXPECT_EQ(play(-1, &last, &max_frame, &at), 0);  // upright all along: no branch
  EXPECT_EQ(max_frame, 1);
  EXPECT_LT(MaxDiff(last, ClampToRanges(ToBodyPose(b), model)), 1e-9);  // it ended at the frame marked `ends`
  EXPECT_EQ(play(0.1, &last, &max_frame, &at), 1);  // pitched forward past 20 deg within the first frame
  EXPECT_EQ(max_frame, 2);
  EXPECT_GT(at, 20 * kDegToRad);
  EXPECT_LT(at, 25 * kDegToRad);  // taken as soon as the estimate passed the limit
  EXPECT_LT(MaxDiff(last, ClampToRanges(ToBodyPose(c), model)), 1e-9);
  EXPECT_EQ(play(0.59, &last, &max_frame, &at), 0);  // past the limit only once the first frame is over
  EXPECT_EQ(max_frame, 1);
}

// The tip feedback: a torso tipping back (its pitch, predicted lead_s ahead from the gyro, below
// back_deg) flexes the frame's hips more and slows its clock, at most max_delay_s in all; one
// tipping forward past fwd_deg opens the hips and runs the clock faster; an upright torso, or a
// frame not marked, plays the frames as they are.
TEST(Keyframe, TheTipFeedbackLeansAndSlowsARiseThatTipsBack) {
  TipFeedback tip{.lead_s = 0.1, .back_deg = -5, .back_hip_kp = 0.5, .back_slow_per_deg = 0.05,
                  .fwd_deg = 40, .fwd_hip_kp = 1.0, .fwd_fast_per_deg = 0.1, .min_rate = 0, .max_rate = 2, .max_delay_s = 0.3};
  EXPECT_TRUE(tip.active());
  EXPECT_NEAR(tip.Predicted(0.1, -2.0), 0.1 - 0.2, 1e-12);
  EXPECT_NEAR(tip.Rate(0), 1, 1e-12);
  EXPECT_NEAR(tip.Rate(-15 * kDegToRad), 0.5, 1e-9);   // 10 deg past -5: 1 - 0.5
  EXPECT_NEAR(tip.Rate(-60 * kDegToRad), 0, 1e-12);    // at most stopped
  EXPECT_NEAR(tip.Rate(45 * kDegToRad), 1.5, 1e-9);    // 5 deg past 40
  EXPECT_NEAR(tip.Rate(80 * kDegToRad), 2, 1e-12);
  EXPECT_NEAR(tip.Hip(-15 * kDegToRad, 1), 0.5 * 10 * kDegToRad, 1e-9);  // more flexion
  EXPECT_NEAR(tip.Hip(50 * kDegToRad, 1), -10 * kDegToRad, 1e-9);        // less
  EXPECT_NEAR(tip.Hip(-90 * kDegToRad, 0.1), 0.1, 1e-12);                // within the limit
  EXPECT_NEAR(tip.Hip(20 * kDegToRad, 1), 0, 1e-12);
  EXPECT_NEAR(tip.Arm(-15 * kDegToRad), 0, 1e-12);  // no arm gain
  TipFeedback arms = tip;
  arms.arm_kp = 2;
  EXPECT_NEAR(arms.Arm(-15 * kDegToRad), 20 * kDegToRad, 1e-9);   // forward
  EXPECT_NEAR(arms.Arm(45 * kDegToRad), -10 * kDegToRad, 1e-9);   // back
  EXPECT_NEAR(arms.Arm(-90 * kDegToRad), 90 * kDegToRad, 1e-9);   // at most 90 deg
  EXPECT_TRUE(TipFeedback{.arm_kp = 1}.active());
  EXPECT_FALSE(TipFeedback{}.active());

  const NaoModel model = Model();
  const PoseDeg squat = Symmetric({.shoulder_pitch = -80}, {.hip_pitch = 64, .knee = -130, .ankle_pitch = 72});
  KeyframeMotion m{"tip", "test", {}};
  m.frames.push_back({squat, 0.1, 0.1});
  m.frames.push_back({StandPose(), 0.6, 0.2});  // the rise
  m.frames.back().tip_feedback = true;
  m.tip = tip;
  EXPECT_NEAR(m.max_s(), m.nominal_s() + 0.3, 1e-12);
  // the torso held at `pitch_deg`, turning at `rate` deg/s; the hips', the knees' and the arms'
  // targets 0.2 s into the rise and the cycles the motion plays
  struct Run {
    double hip, knee;
    int cycles;
    double shoulder = 0;
  };
  auto play = [&](const KeyframeMotion& motion, double pitch_deg, double rate_dps) {
    KeyframePlayer p(model, motion);
    const BodySensors s = Pitched(pitch_deg * kDegToRad, rate_dps * kDegToRad);
    p.Start(s, {});
    BodyPose t;
    Run r{0, 0, 1};
    for (; r.cycles < 1000 && p.Step(s, &t); ++r.cycles)
      if (r.cycles == 20) r = {t.leg(Side::kLeft, kHipPitch), t.leg(Side::kLeft, kKnee), r.cycles, t.up(kRightShoulderPitch)};
    return r;
  };
  const Run upright = play(m, 0, 0);
  KeyframeMotion plain = m;
  plain.frames.back().tip_feedback = false;
  const Run unmarked = play(plain, -30, 0);
  EXPECT_NEAR(upright.hip, unmarked.hip, 1e-12);  // upright: as if unmarked
  EXPECT_EQ(upright.cycles, unmarked.cycles);
  EXPECT_LE(upright.cycles * 0.02, m.nominal_s() + 0.021);
  // tipping back: the hips flexed 0.5 deg per deg past -5, the rise's knees held back (its clock
  // stopped at -30 deg), the motion at most max_delay_s longer
  const Run back = play(m, -30, 0);
  EXPECT_GT(back.hip, unmarked.hip + 5 * kDegToRad);
  EXPECT_LT(back.knee, unmarked.knee - 5 * kDegToRad);  // still nearer the squat's -130
  EXPECT_GT(back.cycles, upright.cycles + 10);
  EXPECT_LE(back.cycles * 0.02, m.max_s() + 0.021);
  // upright but turning back fast (-200 deg/s: -20 deg predicted) reacts the same way
  EXPECT_GT(play(m, 0, -200).hip, unmarked.hip + 3 * kDegToRad);
  // tipping forward: the hips opened, the rise faster
  const Run fwd = play(m, 50, 0);
  EXPECT_LT(fwd.hip, unmarked.hip - 5 * kDegToRad);
  EXPECT_LT(fwd.cycles, upright.cycles - 5);
  // the arms: forward for a torso tipped back, back for one tipped forward (against the same
  // feedback without an arm gain)
  KeyframeMotion with_arms = m;
  with_arms.tip.arm_kp = 1;
  EXPECT_NEAR(play(with_arms, -30, 0).shoulder, back.shoulder + 25 * kDegToRad, 1e-9);
  EXPECT_NEAR(play(with_arms, 50, 0).shoulder, fwd.shoulder - 10 * kDegToRad, 1e-9);
  EXPECT_NEAR(play(with_arms, 0, 0).shoulder, upright.shoulder, 1e-12);
}

// The branch starts its frame from the targets it left: the targets move by at most one cycle's
// blend step when it is taken.
TEST(Keyframe, ABranchIsContinuous) {
  const NaoModel model = Model();
  KeyframeMotion m{"branch", "test", {}};
  m.frames.push_back({Symmetric({.shoulder_pitch = 30}, {.hip_pitch = 40, .knee = -80, .ankle_pitch = 40}), 0.4, 0.2});
  m.frames.back().branch_to = 2;
  m.frames.back().branch_pitch_above_rad = 10 * kDegToRad;
  m.frames.push_back({StandPose(), 0.3, 0.1});
  m.frames.push_back({Symmetric({.shoulder_pitch = -60}, {.hip_pitch = 90, .knee = -120, .ankle_pitch = 60}), 0.3, 0.1});
  KeyframePlayer p(model, m);
  p.Start(Pitched(0), {});
  BodyPose prev, t;
  p.Step(Pitched(0), &prev);
  double pitch = 0;
  for (int n = 0; n < 40; ++n) {
    pitch += 0.02;
    if (!p.Step(Pitched(pitch, 1.0), &t)) break;
    EXPECT_LT(MaxDiff(prev, t), 0.25) << n;  // rad a cycle: no jump
    prev = t;
  }
  EXPECT_EQ(p.branches(), 1);
}

// Every built-in motion keeps its targets in the joints' ranges, for every
// type, and ends within its longest duration.
TEST(Keyframe, BuiltInMotionsStayInRangeAndEnd) {
  for (int type = 0; type <= 4; ++type) {
    const NaoModel model = Model(type);
    std::vector<KeyframeMotion> motions = {GetUpFrontMotion(), GetUpBackMotion(), RollToBackMotion(Lying::kLeftSide),
                                           RollToBackMotion(Lying::kRightSide), KickMotion(Side::kLeft), KickMotion(Side::kRight)};
    for (const KeyframeMotion& m : motions) {
      SCOPED_TRACE(m.name + " type " + std::to_string(type));
      KeyframePlayer p(model, m);
      BodySensors s;
      s.gyro_rps = {2, 2, 2};  // never at rest: every wait runs to its end
      p.Start(s, {});
      BodyPose t;
      int n = 0;
      while (p.Step(s, &t) && n < 10000) {
        ++n;
        for (const HingeRef& h : Hinges(model)) {
          ASSERT_GE(h.in(t), h.spec->min_rad - 1e-12) << h.spec->perceptor;
          ASSERT_LE(h.in(t), h.spec->max_rad + 1e-12) << h.spec->perceptor;
        }
      }
      EXPECT_LE((n + 1) * 0.02, m.max_s() + 0.021);
    }
  }
}

}  // namespace
}  // namespace ka::motion
