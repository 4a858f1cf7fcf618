#include "motion/keyframe.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/geometry.h"

namespace ka::motion {

namespace {


// One arm's hinges: the right side's rolls and elbow yaw have the opposite
// sign (the roll axes point the same way on both sides, nao-motion-facts.md 1.5).
void PutArm(const ArmDeg& a, double side, UpperJoint first, BodyPose* p) {
  p->upper[static_cast<std::size_t>(first)] = a.shoulder_pitch * kDegToRad;
  p->upper[static_cast<std::size_t>(first + 1)] = side * a.shoulder_roll * kDegToRad;
  p->upper[static_cast<std::size_t>(first + 2)] = side * a.elbow_yaw * kDegToRad;
  // the left elbow roll bends at < 0 (range -90..1), the right at > 0
  p->upper[static_cast<std::size_t>(first + 3)] = -side * a.elbow_roll * kDegToRad;
}

void PutLeg(const LegDeg& l, double side, Side s, BodyPose* p) {
  p->leg(s, kHipYawPitch) = l.hip_yaw_pitch * kDegToRad;
  p->leg(s, kHipRoll) = side * l.hip_roll * kDegToRad;
  p->leg(s, kHipPitch) = l.hip_pitch * kDegToRad;
  p->leg(s, kKnee) = l.knee * kDegToRad;
  p->leg(s, kAnklePitch) = l.ankle_pitch * kDegToRad;
  p->leg(s, kAnkleRoll) = side * l.ankle_roll * kDegToRad;
}

double Smooth(double w) { return 0.5 - 0.5 * std::cos(std::numbers::pi * std::clamp(w, 0.0, 1.0)); }

}  // namespace

PoseDeg Symmetric(const ArmDeg& arm, const LegDeg& leg, double neck_pitch_deg) {
  PoseDeg p;
  p.neck_pitch = neck_pitch_deg;
  p.left_arm = p.right_arm = arm;
  p.left_leg = p.right_leg = leg;
  return p;
}

BodyPose ToBodyPose(const PoseDeg& d) {
  BodyPose p;
  p.up(kNeckYaw) = d.neck_yaw * kDegToRad;
  p.up(kNeckPitch) = d.neck_pitch * kDegToRad;
  // left: + roll is away from the body; right: mirrored
  PutArm(d.left_arm, 1.0, kLeftShoulderPitch, &p);
  PutArm(d.right_arm, -1.0, kRightShoulderPitch, &p);
  PutLeg(d.left_leg, 1.0, Side::kLeft, &p);
  PutLeg(d.right_leg, -1.0, Side::kRight, &p);
  return p;
}

BodyPose ClampToRanges(const BodyPose& p, const NaoModel& model) {
  BodyPose out = p;
  for (const HingeRef& h : Hinges(model)) h.in(out) = std::clamp(h.in(p), h.spec->min_rad, h.spec->max_rad);
  return out;
}

double KeyframeMotion::nominal_s() const {
  double t = 0;
  for (const KeyFrame& f : frames) t += f.move_s + f.hold_s;
  return t;
}

double KeyframeMotion::max_s() const {
  double t = nominal_s();
  for (const KeyFrame& f : frames) t += f.wait_stable_max_s + f.wait_pitch_max_s + (f.tip_feedback && tip.active() ? tip.max_delay_s : 0.0);
  return t;
}

TipFeedback::Past TipFeedback::PastThresholds(double predicted_rad) const {
  return {std::max(0.0, back_deg * kDegToRad - predicted_rad), std::max(0.0, predicted_rad - fwd_deg * kDegToRad)};
}

double TipFeedback::Rate(double predicted_rad) const {
  const Past p = PastThresholds(predicted_rad);
  return std::clamp(1.0 - back_slow_per_deg * p.back_rad / kDegToRad + fwd_fast_per_deg * p.fwd_rad / kDegToRad, min_rate, max_rate);
}

double TipFeedback::Arm(double predicted_rad) const {
  const Past p = PastThresholds(predicted_rad);
  const double limit = 90 * kDegToRad;
  return std::clamp(arm_kp * (p.back_rad - p.fwd_rad), -limit, limit);
}

double TipFeedback::Hip(double predicted_rad, double limit_rad) const {
  const Past p = PastThresholds(predicted_rad);
  return std::clamp(back_hip_kp * p.back_rad - fwd_hip_kp * p.fwd_rad, -limit_rad, limit_rad);
}

KeyframePlayer::KeyframePlayer(const NaoModel& model, KeyframeMotion motion, double cycle_s)
    : model_(model), motion_(std::move(motion)), cycle_s_(cycle_s) {
  for (const KeyFrame& f : motion_.frames) {
    poses_.push_back(ClampToRanges(ToBodyPose(f.pose), model_));
    balances_ = balances_ || f.balance;
    estimates_ = estimates_ || f.wait_pitch_max_s > 0 || f.branch_to >= 0;
    tips_ = tips_ || f.tip_feedback;
  }
  balances_ = balances_ && (motion_.balance.kp != 0 || motion_.balance.kd_s != 0 || motion_.balance.hip_kp != 0);
  tips_ = tips_ && motion_.tip.active();
  estimates_ = estimates_ || balances_ || tips_;
}

void KeyframePlayer::Start(const BodySensors& sensed, const BodyPose& /*last_targets*/) {
  from_ = ClampToRanges(sensed.joints, model_);
  t_ = frame_t_ = lost_s_ = 0;
  tip_pitch_rad_ = 0;
  frame_ = 0;
  still_cycles_ = 0;
  pitch_wait_from_s_ = -1;
  branches_ = 0;
  last_done_ = -1;
  branch_from_.reset();
  last_targets_ = from_;
  if (estimates_) torso_.ResetFromAcc(sensed.acc_mps2);
  balance_chain_.reset();
  done_ = false;
}

bool KeyframePlayer::Step(const BodySensors& sensed, BodyPose* targets) {
  const int n = static_cast<int>(poses_.size());
  if (!done_) {
    t_ += cycle_s_;
    if (estimates_) torso_.UpdateOurFrame(sensed.gyro_rps, sensed.acc_mps2, cycle_s_);
    double rate = 1;
    const TipFeedback& tip = motion_.tip;
    if (tips_) tip_pitch_rad_ = tip.Predicted(torso_.attitude().pitch_rad, sensed.gyro_rps.y());
    if (tips_ && frame_ < n && motion_.frames[static_cast<std::size_t>(frame_)].tip_feedback) {
      rate = tip.Rate(tip_pitch_rad_);
      if (lost_s_ >= tip.max_delay_s) rate = std::max(rate, 1.0);  // put off long enough: on at least at 1
    }
    const double before = frame_t_;
    frame_t_ = std::max(0.0, frame_t_ + rate * cycle_s_);
    lost_s_ += cycle_s_ - (frame_t_ - before);
  }
  // the frames whose time is up, a wait for rest ending when the gyro is still
  constexpr double kEps = 1e-9;
  while (!done_ && frame_ < n) {
    const KeyFrame& f = motion_.frames[static_cast<std::size_t>(frame_)];
    const double end = f.move_s + f.hold_s;
    if (frame_t_ + kEps < end) break;
    if (f.wait_stable_max_s > 0 && pitch_wait_from_s_ < 0) {
      const bool still = sensed.gyro_rps.cwiseAbs().maxCoeff() < motion_.stable_gyro_rps;
      still_cycles_ = still ? still_cycles_ + 1 : 0;
      if (still_cycles_ < motion_.stable_cycles && frame_t_ + kEps < end + f.wait_stable_max_s) break;
    }
    if (f.wait_pitch_max_s > 0) {
      if (pitch_wait_from_s_ < 0) pitch_wait_from_s_ = frame_t_;  // the wait for a pitch starts now
      if (torso_.attitude().pitch_rad >= f.wait_pitch_below_rad && frame_t_ + kEps < pitch_wait_from_s_ + f.wait_pitch_max_s) break;
    }
    // after a wait the next frame starts now, else where this one's time ended
    frame_t_ = f.wait_stable_max_s > 0 || f.wait_pitch_max_s > 0 ? 0 : frame_t_ - end;
    still_cycles_ = 0;
    pitch_wait_from_s_ = -1;
    lost_s_ = 0;
    branch_from_.reset();
    last_done_ = frame_;
    frame_ = f.ends ? n : frame_ + 1;
  }
  // a branch: the torso pitched too far forward while this frame plays
  if (!done_ && frame_ < n) {
    const KeyFrame& f = motion_.frames[static_cast<std::size_t>(frame_)];
    if (f.branch_to > frame_ && f.branch_to < n && torso_.attitude().pitch_rad > f.branch_pitch_above_rad) {
      frame_ = f.branch_to;
      frame_t_ = cycle_s_;
      still_cycles_ = 0;
      pitch_wait_from_s_ = -1;
      lost_s_ = 0;
      branch_from_ = last_targets_;
      ++branches_;
    }
  }
  if (done_ || frame_ >= n) {
    done_ = true;
    *targets = last_done_ >= 0 ? poses_[static_cast<std::size_t>(last_done_)] : n > 0 ? poses_.back() : from_;
    return false;
  }
  const KeyFrame& f = motion_.frames[static_cast<std::size_t>(frame_)];
  const BodyPose& prev = branch_from_ ? *branch_from_ : frame_ == 0 ? from_ : poses_[static_cast<std::size_t>(frame_ - 1)];
  const double w = f.move_s > 0 ? Smooth(frame_t_ / f.move_s) : 1.0;
  *targets = Blend(prev, poses_[static_cast<std::size_t>(frame_)], w);
  const AnkleBalance& b = motion_.balance;
  // only on the ground: a foot in the air has no pitch against it
  if (balances_ && f.balance && sensed.foot_contact[0] && sensed.foot_contact[1]) {
    double chain = 0;
    for (Side s : {Side::kLeft, Side::kRight})
      chain += 0.5 * (sensed.joints.leg(s, kHipPitch) + sensed.joints.leg(s, kKnee) + sensed.joints.leg(s, kAnklePitch));
    const double feet_pitch = torso_.attitude().pitch_rad - chain;
    // the feet's pitch rate: the torso's less the chain's (a planned rise turns the torso, not the feet)
    const double feet_rate = balance_chain_ ? sensed.gyro_rps.y() - (chain - *balance_chain_) / cycle_s_ : 0.0;
    balance_chain_ = chain;
    const double limit = b.max_deg * kDegToRad;
    const double d = std::clamp(b.kp * feet_pitch + b.kd_s * feet_rate, -limit, limit);
    // the hip strategy: a body tipping forward over its toes straightens its torso back
    const double h = std::clamp(b.hip_kp * std::max(0.0, feet_pitch), 0.0, limit);
    for (Side s : {Side::kLeft, Side::kRight}) {
      targets->leg(s, kAnklePitch) += d;
      targets->leg(s, kHipPitch) -= h;
    }
    *targets = ClampToRanges(*targets, model_);
  } else {
    balance_chain_.reset();
  }
  // the tip feedback's hips: more flexion for a torso tipping back, less for one tipping forward
  if (tips_ && f.tip_feedback) {
    const double h = motion_.tip.Hip(tip_pitch_rad_, b.max_deg * kDegToRad);
    for (Side s : {Side::kLeft, Side::kRight}) targets->leg(s, kHipPitch) += h;
    const double arm = motion_.tip.Arm(tip_pitch_rad_);
    targets->up(kLeftShoulderPitch) += arm;
    targets->up(kRightShoulderPitch) += arm;
    *targets = ClampToRanges(*targets, model_);
  }
  last_targets_ = *targets;
  return true;
}

BodyPose KeyframePlayer::At(double t) const {
  double start = 0;
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    const KeyFrame& f = motion_.frames[i];
    if (t < start + f.move_s + f.hold_s) {
      const BodyPose& prev = i == 0 ? from_ : poses_[i - 1];
      return Blend(prev, poses_[i], f.move_s > 0 ? Smooth((t - start) / f.move_s) : 1.0);
    }
    start += f.move_s + f.hold_s;
  }
  return poses_.empty() ? from_ : poses_.back();
}

}  // namespace ka::motion
