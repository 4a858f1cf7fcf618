#include "motion/walk.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ka::motion {

namespace {
constexpr double kPi = std::numbers::pi;
Side Other(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }
int Index(Side s) { return static_cast<int>(s); }
}  // namespace

Status WalkParams::Validate() const {
  if (!(step_period_s >= 2 * cycle_s && cycle_s > 0)) return Status::Error("walk.step_period_s must be at least two cycles");
  if (!(step_height_m >= 0 && crouch_m >= 0 && sway_m >= 0 && foot_gap_m >= 0))
    return Status::Error("walk heights, crouch, sway and gap must not be negative");
  if (!(max_step_x_m >= 0 && max_step_back_m >= 0 && max_step_y_m >= 0 && max_turn_rad >= 0))
    return Status::Error("walk step limits must not be negative");
  return Status::Ok();
}

void Describe(WalkParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "walk");
  r.Add("step_period_s", &p.step_period_s, "s", "duration of one step", "ours", {0.04, 5});
  r.Add("step_height_m", &p.step_height_m, "m", "lift of the swing foot", "ours", {0, 0.2});
  r.Add("crouch_m", &p.crouch_m, "m", "torso lowered from the straight legs", "ours", {0, 0.2});
  r.Add("sway_m", &p.sway_m, "m", "torso shifted over the support foot", "ours", {0, 0.1});
  r.Add("foot_gap_m", &p.foot_gap_m, "m", "extra width between the feet beyond the hips", "ours", {0, 0.2});
  r.Add("max_step_x_m", &p.max_step_x_m, "m", "body advance per step forward", "ours", {0, 0.3});
  r.Add("max_step_back_m", &p.max_step_back_m, "m", "body advance per step backwards", "ours", {0, 0.3});
  r.Add("max_step_y_m", &p.max_step_y_m, "m", "body move per step sideways", "ours; cut from 0.04 after live runs fell at 0.03 and 0.04 (docs/motion.md)", {0, 0.2});
  r.Add("max_turn_rad", &p.max_turn_rad, "rad", "body turn per step", "ours", {0, 1.5});
  r.Add("cycle_s", &p.cycle_s, "s", "control cycle", "SimSpark SetSimStep(0.02) (simspark-facts.md 2.1)", {0.001, 1});
}

Walk::Walk(const NaoModel& model, const WalkParams& p)
    : model_(model), p_(p), neutral_{NeutralFoot(model.leg(Side::kLeft)), NeutralFoot(model.leg(Side::kRight))} {
  // start from the crouched stance, solved from straight legs
  for (Side s : {Side::kLeft, Side::kRight}) q_[Index(s)] = LegInverse(model_.leg(s), Target(s), LegAngles{}).q;
}

FootPose Walk::Target(Side s) const {
  const FootPlan& f = feet_[Index(s)];
  const double side = s == Side::kLeft ? 1.0 : -1.0;
  // the torso over the support foot: both feet shift the other way
  const double sway = (support_ == Side::kLeft ? -1.0 : 1.0) * p_.sway_m * std::sin(kPi * std::min(phase_, 1.0));
  FootPose t = neutral_[Index(s)];
  t.ankle += Eigen::Vector3d(f.x, f.y + side * 0.5 * p_.foot_gap_m + sway, p_.crouch_m + f.lift);
  t.rotation = Eigen::AngleAxisd(f.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

void Walk::StartStep(const WalkRequest& r) {
  support_ = Other(support_);
  const Side swing = Other(support_);
  const double T = p_.step_period_s;
  const double sx = std::clamp(r.vx_mps * T, -p_.max_step_back_m, p_.max_step_x_m);
  const double sy = std::clamp(r.vy_mps * T, -p_.max_step_y_m, p_.max_step_y_m);
  const double st = std::clamp(r.omega_rps * T, -p_.max_turn_rad, p_.max_turn_rad);
  start_ = feet_;
  FootPlan& sw = end_[Index(swing)];
  FootPlan& su = end_[Index(support_)];
  // forward: the feet pass each other, ending half a step ahead and behind
  sw.x = 0.5 * sx;
  su.x = -0.5 * sx;
  // sideways and turning: the leading foot opens while it swings; the
  // other closes up to it, and the body moves as the leading foot supports
  const Side lead_y = sy >= 0 ? Side::kLeft : Side::kRight;
  const Side lead_t = st >= 0 ? Side::kLeft : Side::kRight;
  sw.y = swing == lead_y ? 2 * sy : 0.0;
  su.y = 0.0;
  sw.yaw = swing == lead_t ? 2 * st : 0.0;
  su.yaw = 0.0;
  sw.lift = su.lift = 0.0;
  phase_ = 0.0;
}

void Walk::Step(const WalkRequest& request) {
  if (phase_ >= 1.0 - 1e-9) StartStep(request);
  const FootPlan before = feet_[Index(support_)];
  phase_ = std::min(1.0, phase_ + p_.cycle_s / p_.step_period_s);
  const Side swing = Other(support_);
  // the support foot moves at a constant rate: the body's speed
  FootPlan& su = feet_[Index(support_)];
  const FootPlan& s0 = start_[Index(support_)];
  const FootPlan& s1 = end_[Index(support_)];
  su.x = s0.x + (s1.x - s0.x) * phase_;
  su.y = s0.y + (s1.y - s0.y) * phase_;
  su.yaw = s0.yaw + (s1.yaw - s0.yaw) * phase_;
  su.lift = 0.0;
  // the swing foot on a smooth path, lifted in the middle
  FootPlan& sw = feet_[Index(swing)];
  const FootPlan& w0 = start_[Index(swing)];
  const FootPlan& w1 = end_[Index(swing)];
  const double e = 0.5 * (1.0 - std::cos(kPi * phase_));
  sw.x = w0.x + (w1.x - w0.x) * e;
  sw.y = w0.y + (w1.y - w0.y) * e;
  sw.yaw = w0.yaw + (w1.yaw - w0.yaw) * e;
  sw.lift = p_.step_height_m * std::sin(kPi * phase_);
  // the body moved as the support foot moved back
  odo_ = {before.x - su.x, before.y - su.y, before.yaw - su.yaw};
  // the joints, seeded with the last cycle's
  ik_ok_ = true;
  for (Side s : {Side::kLeft, Side::kRight}) {
    const IkResult r = LegInverse(model_.leg(s), Target(s), q_[Index(s)]);
    q_[Index(s)] = r.q;
    ik_ok_ = ik_ok_ && r.converged;
  }
}

}  // namespace ka::motion
