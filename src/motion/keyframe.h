// Key-frame motions: a sequence of whole-body poses, each reached over a
// duration from where the body is and optionally held, with an optional
// wait until the gyro says the body has come to rest. The get-ups and the
// kick are key-frame motions (getup.h, kick.h).
//
// Poses are written in degrees with mirrored roll signs (`PoseDeg`), so a
// motion reads like a table of joint angles: for both sides, a roll or an
// elbow angle > 0 moves the limb away from the body's midline; pitch angles
// have the server's signs (nao-motion-facts.md 1.5): shoulder pitch + raises
// the arm forward (-90 is down), hip pitch + swings the thigh forward, knee -
// flexes, ankle pitch + lifts the toes. `ToBodyPose` turns them into the
// server's hinge angles (radians).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motion/body.h"
#include "motion/imu.h"
#include "motion/nao_model.h"

namespace ka::motion {

struct ArmDeg {
  double shoulder_pitch = -90;  // deg, + raises the arm forward; -90 down along the body
  double shoulder_roll = 0;     // deg, + away from the body
  double elbow_yaw = 0;         // deg, the forearm's twist (mirrored)
  double elbow_roll = 0;        // deg, + bends the elbow (forearm towards the midline)
};
struct LegDeg {
  double hip_yaw_pitch = 0;  // deg, -90..1: < 0 turns the toes out and the thigh forward-out
  double hip_roll = 0;       // deg, + the leg away from the midline
  double hip_pitch = 0;      // deg, + thigh forward
  double knee = 0;           // deg, - flexes
  double ankle_pitch = 0;    // deg, + toes up
  double ankle_roll = 0;     // deg, + the sole turned to face outward (mirrored as hip_roll)
};
struct PoseDeg {
  double neck_yaw = 0, neck_pitch = 0;  // deg
  ArmDeg left_arm, right_arm;
  LegDeg left_leg, right_leg;
};
// Both sides alike.
PoseDeg Symmetric(const ArmDeg& arm, const LegDeg& leg, double neck_pitch_deg = 0);
// The server's hinge angles (rad) of a pose; the toes of type 4 at 0.
BodyPose ToBodyPose(const PoseDeg& p);
// Every hinge of `p` clipped into its range on `model`.
BodyPose ClampToRanges(const BodyPose& p, const NaoModel& model);

struct KeyFrame {
  PoseDeg pose;
  double move_s = 0.2;  // s, to reach the pose from the one before (from the body's own pose for the first)
  double hold_s = 0;    // s, held after it is reached
  // s; > 0: after the hold, wait until every gyro axis is below the motion's
  // stable_gyro_rps for stable_cycles cycles, at most this long
  double wait_stable_max_s = 0;
  // true: while this frame plays, the ankles balance the body on its soles (KeyframeMotion::balance)
  bool balance = false;
  // s; > 0: after the hold (and any wait for rest), wait until the torso's estimated pitch
  // (TorsoEstimator from the motion's start, > 0 forward) is below wait_pitch_below_rad, at most this long
  double wait_pitch_max_s = 0;
  double wait_pitch_below_rad = 0;  // rad
  // a later frame's index: while this frame plays, a torso whose estimated pitch rises above
  // branch_pitch_above_rad makes the motion go on at frame branch_to (reached from the targets of
  // that moment); -1 (or not later): none
  int branch_to = -1;
  double branch_pitch_above_rad = 0;  // rad
  // true: the motion ends after this frame (the frames after it are played only after a branch)
  bool ends = false;
  // true: while this frame plays, the tip feedback (KeyframeMotion::tip) drives its clock and hips
  bool tip_feedback = false;
};

// Ankle feedback for the frames marked `balance`: the feet's pitch from the
// ground is the torso's pitch (TorsoEstimator's, from the motion's start) less
// the legs' sensed pitch chain (hip + knee + ankle, 0 with flat feet under an
// upright torso). A body rocking onto its toes (> 0) or heels (< 0) has both
// ankle targets moved against it, and the feet's pitch rate damped, so a rise
// from a squat ends on flat soles instead of tipping over. It acts only while
// both soles touch the ground (FRP). 0 gains: none.
struct AnkleBalance {
  double kp = 0;        // deg of ankle pitch per deg of the feet's pitch
  double kd_s = 0;      // deg of ankle pitch per deg/s of the feet's pitch rate
  double max_deg = 25;  // deg, the largest correction
  // deg of hip pitch taken off (the torso straightened back over the feet) per deg of the feet's
  // pitch forward; at most max_deg. 0: none
  double hip_kp = 0;
};

// Feedback from the torso's tipping for the frames marked `tip_feedback` (a rise from a squat):
// the torso's pitch predicted lead_s ahead, e = the estimate (TorsoEstimator's, > 0 forward) +
// lead_s times the gyro's pitch rate. Past back_deg backwards (e < back_deg) the hips flex
// back_hip_kp deg more per deg (the torso leant forward over the feet) and the frame's clock slows
// by back_slow_per_deg per deg (below 0 it runs backwards: the rise goes back towards the squat);
// past fwd_deg forwards the hips flex fwd_hip_kp deg less per deg and the clock runs
// fwd_fast_per_deg per deg faster. The clock's rate is kept within [min_rate, max_rate], and once
// a frame has lost max_delay_s against its nominal time it runs at least at 1, so the frame ends
// at most max_delay_s late. The hips' change is at most AnkleBalance::max_deg. The arms swing
// forward arm_kp deg per deg past back_deg, back as much per deg past fwd_deg. 0 gains: none.
struct TipFeedback {
  double lead_s = 0;              // s
  double back_deg = -90;          // deg, < 0 backwards
  double back_hip_kp = 0;         // deg of hip flexion per deg
  double back_slow_per_deg = 0;   // 1/deg
  double fwd_deg = 90;            // deg
  double fwd_hip_kp = 0;          // deg of hip extension per deg
  double fwd_fast_per_deg = 0;    // 1/deg
  double min_rate = 0;            // the slowest clock (< 0: backwards)
  double max_rate = 2;            // the fastest clock
  double max_delay_s = 0.5;       // s, the most a frame's end is put off
  // deg of shoulder pitch (both arms, + forward) per deg past back_deg backwards, and taken off
  // per deg past fwd_deg forwards; at most 90 deg either way
  double arm_kp = 0;
  bool active() const { return back_hip_kp != 0 || back_slow_per_deg != 0 || fwd_hip_kp != 0 || fwd_fast_per_deg != 0 || arm_kp != 0; }
  // the predicted pitch (rad) for an estimate and a gyro pitch rate (rad, rad/s)
  double Predicted(double pitch_rad, double rate_rps) const { return pitch_rad + lead_s * rate_rps; }
  // the frame clock's rate for a predicted pitch (rad), before the delay limit
  double Rate(double predicted_rad) const;
  // rad of hip pitch added (> 0 more flexion) for a predicted pitch (rad), within +-limit_rad
  double Hip(double predicted_rad, double limit_rad) const;
  // rad of shoulder pitch added (> 0 the arms forward) for a predicted pitch (rad), within +-90 deg
  double Arm(double predicted_rad) const;

 private:
  struct Past {
    double back_rad, fwd_rad;  // how far a predicted pitch lies past back_deg backwards and past fwd_deg forwards (0: not past)
  };
  Past PastThresholds(double predicted_rad) const;
};

struct KeyframeMotion {
  std::string name;
  std::string source;  // where the angles come from
  std::vector<KeyFrame> frames;
  double stable_gyro_rps = 0.35;  // rad/s (20 deg/s), at rest for wait_stable_max_s; ours
  int stable_cycles = 3;          // consecutive cycles at rest; ours
  AnkleBalance balance{};         // for the frames marked `balance`
  TipFeedback tip{};              // for the frames marked `tip_feedback`
  // s, the motion's length without its waits for rest (with branches or ends: the longest
  // path, every frame; a branch goes only forward)
  double nominal_s() const;
  // s, the longest it can take (every wait to its end, every tip feedback's delay)
  double max_s() const;
};

// Plays a KeyframeMotion: each frame's pose reached at the end of its
// move_s on a smooth (1 - cos)/2 blend from the previous frame's (the first
// from the sensed pose), every target clipped into the joint's range.
class KeyframePlayer : public Skill {
 public:
  KeyframePlayer(const NaoModel& model, KeyframeMotion motion, double cycle_s = 0.02);
  void Start(const BodySensors& sensed, const BodyPose& last_targets) override;
  bool Step(const BodySensors& sensed, BodyPose* targets) override;

  // The targets at `t` s after the start with no waits for rest (for tests).
  BodyPose At(double t) const;
  const KeyframeMotion& motion() const { return motion_; }
  double elapsed_s() const { return t_; }
  int frame() const { return frame_; }  // the frame being played, frames().size() when done
  int branches() const { return branches_; }  // how often a frame's branch was taken since the start
  // rad, the torso's pitch the balance feedback, the waits for a pitch and the branches use
  // (> 0 forward), kept from the start (0 for a motion with none of them)
  double torso_pitch_rad() const { return torso_.attitude().pitch_rad; }
  // s, how much the current frame's clock lags the time it has played (the tip feedback's slowing)
  double frame_lost_s() const { return lost_s_; }

 private:
  NaoModel model_;
  KeyframeMotion motion_;
  std::vector<BodyPose> poses_;  // the frames' poses, clipped
  double cycle_s_;
  BodyPose from_;                // the body's pose at the start
  double t_ = 0;                 // s since the start
  double frame_t_ = 0;           // s into the current frame (its own clock: the tip feedback may warp it)
  double lost_s_ = 0;            // s the current frame's clock has lost against the time it has played
  double tip_pitch_rad_ = 0;     // rad, the tip feedback's predicted pitch this cycle
  int frame_ = 0;
  int still_cycles_ = 0;
  int branches_ = 0;                     // branches taken since the start
  int last_done_ = -1;                   // the frame played last to its end; -1: none yet
  BodyPose last_targets_;                // the targets of the last cycle
  std::optional<BodyPose> branch_from_;  // the targets the branch left from: the frame it went to starts there
  double pitch_wait_from_s_ = -1;  // s into the frame its wait for a pitch began; < 0: not yet
  bool balances_ = false;        // a frame is marked and a gain is set
  bool tips_ = false;            // a frame is marked tip_feedback and a gain is set
  bool estimates_ = false;       // the balance, the tip feedback, a wait for a pitch or a branch needs the torso's estimate
  TorsoEstimator torso_;         // from the start: the torso's pitch for the balance, the waits and the branches
  std::optional<double> balance_chain_;  // rad, the legs' pitch chain the balance saw last cycle
  bool done_ = true;
};

}  // namespace ka::motion
