// Getting up after a fall: key-frame get-ups from the front and from the
// back (our own poses, designed on rcssserver3d 0.7.2, docs/motion.md), and
// the choice of one by how the robot lies. A robot on its side is rolled
// onto its back first (as UT Austin Villa treats a side fall as a back
// fall, nao-motion-facts.md 2.1). With getup.back_roll_over, a robot on its
// back first rolls over onto its front and then gets up from the front
// (off by default: docs/motion.md).
//
// The get-up decides from the robot's own sensors only: ACC at its start
// for the side it lies on (FallDetector's Classify), and after a roll-over
// the low-passed ACC for whether it lies face down.
#pragma once

#include <memory>

#include "core/params.h"
#include "core/status.h"
#include "motion/fall.h"
#include "motion/keyframe.h"

namespace ka::motion {

struct GetUpParams {
  double time_scale = 1.0;     // every frame's move and hold time multiplied by this; ours
  double settle_max_s = 0.6;   // s, the longest a get-up waits for rest before its last rise; ours
  // the ankle balance of the back get-up's squat and rise (AnkleBalance, keyframe.h)
  double balance_kp = 0.66;    // deg of ankle per deg of the feet's pitch; ours, found by scripts/getup-cma.py (docs/motion.md)
  double balance_kd_s = 0;     // deg of ankle per deg/s of the feet's pitch rate
  bool balance_squat = true;   // the squat balanced too, not only the rise
  double balance_max_deg = 25; // deg, the largest ankle correction
  double balance_hip_kp = 0.57;  // deg of hip pitch (less flexion) per deg of the feet's pitch forward; 0: none; ours, scripts/getup-cma.py
  // the back get-up's legs snap in only once the torso lies back (its estimated pitch below
  // snap_wait_pitch_deg), waiting at most snap_wait_max_s after the legs are thrown down; 0: no wait
  double snap_wait_max_s = 0;       // s
  double snap_wait_pitch_deg = -70; // deg, < 0 backwards
  // the sit-up catch: a torso that sits up past situp_pitch_deg in the back get-up's jackknife
  // (it would fall back flat before the snap) has the legs snapped in at once, the arms at
  // situp_shoulder_pitch_deg instead of thrown down, then squats and stands
  bool situp_catch = true;
  double situp_pitch_deg = -10;           // deg, < 0 backwards
  double situp_shoulder_pitch_deg = -36;  // deg, the arms while the legs snap in (-90 down, 0 forward)
  double squat_wait_max_s = 0;      // s, the back get-up's squat waits at most this for rest before the rise; 0: none
  // the tip feedback of the back get-up's rise (TipFeedback, keyframe.h; the keys getup.tip_*): the
  // torso's pitch predicted lead_s ahead; past back_deg backwards the hips flex more and the rise's
  // clock slows (below 0: back towards the squat), past fwd_deg forwards the hips open and the clock
  // runs faster; every gain 0 by default (off); tip_squat: the squats too
  bool tip_squat = true;
  TipFeedback tip{.lead_s = 0.1, .back_deg = -5, .fwd_deg = 40};
  // the roll-over from the back (RollToFrontMotion): on the back, the robot first rolls onto its
  // front (towards the side ACC says lies lower), then the front get-up runs; if it does not lie
  // face down at the roll's end, the back get-up runs instead
  bool back_roll_over = false;         // ours; off by default (docs/motion.md)
  double roll_over_time_scale = 1.0;   // the roll's move and hold times multiplied by this (and by time_scale); ours
  double roll_over_done_deg = 40;      // deg: the low-passed up direction this near the torso's -x: face down, the roll ends; ours
  double roll_over_filter_tau_s = 0.06;  // s, the time constant of the roll's ACC low-pass; ours
  // after the roll: the front get-up's first frame (the body stretched) times this, and the
  // longest wait for rest in the forward-fall pose before it (s; 0: none); ours, after trials (docs/motion.md)
  double roll_over_front_prep_scale = 1.0;
  double roll_over_settle_max_s = 0.5;
  Status Validate() const;
};
void Describe(GetUpParams& p, ParamRegistry& r);  // keys "getup.<field>"

// The stand every get-up ends in and the kick starts from: legs bent
// (hip 20, knee -40, ankle 20 deg), arms down a little away from the body; ours.
PoseDeg StandPose();

enum class GetUpFrom { kFront = 0, kBack };
const char* GetUpName(GetUpFrom f);
// Face down: from the front; on the back or a side: from the back.
GetUpFrom ChooseGetUp(Lying l);

// The key frames (ours, designed on rcssserver3d 0.7.2, docs/motion.md).
KeyframeMotion GetUpFrontMotion(const GetUpParams& p = {});
KeyframeMotion GetUpBackMotion(const GetUpParams& p = {});
// The back get-up's first frame of the sit-up catch (GetUpParams::situp_catch).
inline constexpr int kSitUpCatchFrame = 5;
// From a side onto the back: the upper arm swung across and the legs opened; ours.
KeyframeMotion RollToBackMotion(Lying side, const GetUpParams& p = {});
// From the back onto the front, rolling over `side` (kLeftSide or kRightSide: the side that
// goes down first); ours (getup.back_roll_over, docs/motion.md).
KeyframeMotion RollToFrontMotion(Lying side, const GetUpParams& p = {});
// The front get-up as it runs after the roll-over: the arms out to the sides, the pose a forward
// fall leaves it in, then GetUpFrontMotion (its first frame's times by roll_over_front_prep_scale).
KeyframeMotion GetUpFrontAfterRollMotion(const GetUpParams& p = {});

// The get-up for how the robot lies at Start (from ACC): a side first rolls
// onto the back, then the back get-up runs; on the back with getup.back_roll_over,
// it rolls onto the front first and, lying face down at the roll's end (or as
// soon as the low-passed ACC says so), gets up from the front (else from the
// back); upright, it only stands.
class GetUp : public Skill {
 public:
  GetUp(const NaoModel& model, const GetUpParams& p = {}, double cycle_s = 0.02);
  void Start(const BodySensors& sensed, const BodyPose& last_targets) override;
  bool Step(const BodySensors& sensed, BodyPose* targets) override;

  Lying lying_at_start() const { return lying_; }
  // the get-up that runs (after a roll-over: the one chosen at its end)
  GetUpFrom chosen() const { return chosen_; }
  // a roll-over from the back is running or ran since Start
  bool rolled_over() const { return rolled_over_; }
  // the roll (onto the back or the front) is still running
  bool rolling() const { return rolling_; }
  // s, the longest the chosen get-up can take (with every wait)
  double max_s() const;
  // rad, the torso's pitch its balance uses (> 0 forward; KeyframePlayer::torso_pitch_rad)
  double torso_pitch_rad() const { return main_ ? main_->torso_pitch_rad() : 0; }

 private:
  NaoModel model_;
  GetUpParams p_;
  double cycle_s_;
  Lying lying_ = Lying::kUpright;
  GetUpFrom chosen_ = GetUpFrom::kBack;
  std::unique_ptr<KeyframePlayer> roll_, main_;
  bool rolling_ = false;
  bool rolled_over_ = false;   // the roll is RollToFrontMotion
  Eigen::Vector3d roll_acc_;   // m/s^2, ACC low-passed during the roll-over
  // the main get-up for lying `l` (after a roll-over: its first frame scaled by roll_over_front_prep_scale)
  void ChooseMain(Lying l, bool after_roll_over = false);
};

}  // namespace ka::motion
