#include "motion/walk.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/geometry.h"

namespace ka::motion {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kGravity = 9.81;  // m/s^2, SimSpark's (simspark-facts.md 2.1)
// How far a support foot may be carried in past its nominal place (legs
// cannot cross) or turned in (the hip yaw-pitch turns only outwards); ours.
constexpr double kMaxInwardM = 0.01;
constexpr double kStill = 1e-9;  // a step or offset this small is none

Side Other(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }
int Index(Side s) { return static_cast<int>(s); }
double Sign(Side s) { return s == Side::kLeft ? 1.0 : -1.0; }

bool AtRest(const FootPlan& f) { return std::abs(f.x) + std::abs(f.y) + std::abs(f.yaw) < 1e-6; }
bool Zero(const WalkOdometry& d) { return std::abs(d.dx_m) + std::abs(d.dy_m) + std::abs(d.dtheta_rad) < kStill; }
// a + the change towards b, the change at most `limit`
double Toward(double a, double b, double limit) { return a + std::clamp(b - a, -limit, limit); }
// The body's motion after a share `f` of a step's Δ: translated, then turned.
Pose2 Partial(const WalkOdometry& d, double f) { return {{f * d.dx_m, f * d.dy_m}, f * d.dtheta_rad}; }
}  // namespace

Status WalkParams::Validate() const {
  if (!(step_period_s >= 2 * cycle_s && cycle_s > 0)) return Status::Error("walk.step_period_s must be at least two cycles");
  if (!(step_height_m >= 0 && crouch_m >= 0 && sway_m >= 0 && foot_gap_m >= 0 && pendulum_height_m > 0))
    return Status::Error("walk heights, crouch, sway and gap must not be negative, the pendulum's height positive");
  if (!(max_step_x_m >= 0 && max_step_back_m >= 0 && max_step_y_m >= 0 && max_turn_rad >= 0))
    return Status::Error("walk step limits must not be negative");
  if (!(accel_x_m > 0 && accel_y_m > 0 && accel_turn_rad > 0)) return Status::Error("walk acceleration limits must be positive");
  if (!(max_combined > 0)) return Status::Error("walk.max_combined must be positive");
  if (!(yaw_feedback >= 0 && max_yaw_correction_rad >= 0)) return Status::Error("walk yaw feedback must not be negative");
  return Status::Ok();
}

void Describe(WalkParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "walk");
  r.Add("step_period_s", &p.step_period_s, "s", "duration of one step", "ours", {0.04, 5});
  r.Add("step_height_m", &p.step_height_m, "m", "lift of the swing foot", "ours", {0, 0.2});
  r.Add("crouch_m", &p.crouch_m, "m", "torso lowered from the straight legs", "ours", {0, 0.2});
  r.Add("sway_m", &p.sway_m, "m", "largest torso shift over the support foot", "ours", {0, 0.1});
  r.Add("pendulum_height_m", &p.pendulum_height_m, "m", "height of the sway's inverted pendulum (cosh shape)",
        "ours, after UT Austin Villa's cosh-shaped shift (nao-motion-facts.md 2.1)", {0.05, 2});
  r.Add("foot_gap_m", &p.foot_gap_m, "m", "extra width between the feet beyond the hips", "ours", {0, 0.2});
  r.Add("foot_x_m", &p.foot_x_m, "m", "both feet ahead of the hips", "ours", {-0.1, 0.1});
  r.Add("torso_pitch_rad", &p.torso_pitch_rad, "rad", "torso leaned forward over the feet", "ours", {-0.5, 0.5});
  r.Add("max_step_x_m", &p.max_step_x_m, "m", "body advance per step forward", "ours", {0, 0.3});
  r.Add("max_step_back_m", &p.max_step_back_m, "m", "body advance per step backwards", "ours", {0, 0.3});
  r.Add("max_step_y_m", &p.max_step_y_m, "m", "body move per step sideways",
        "ours, raised from 0.035 after live runs on rcssserver3d 0.7.2 sync mode (docs/motion.md)", {0, 0.2});
  r.Add("max_turn_rad", &p.max_turn_rad, "rad", "body turn per step",
        "ours, raised from 0.25 after live runs on rcssserver3d 0.7.2 sync mode (docs/motion.md)", {0, 1.5});
  r.Add("max_combined", &p.max_combined, "", "largest length of the step's shares of its three limits (forward, sideways, turn)",
        "ours, after live soccer runs on rcssserver3d 0.7.2 sync mode: steps at all three limits fell backwards (docs/motion.md)",
        {0.1, 1.8});
  r.Add("accel_x_m", &p.accel_x_m, "m", "largest change of the forward step between steps", "ours", {1e-4, 0.3});
  r.Add("accel_y_m", &p.accel_y_m, "m", "largest change of the sideways step between steps", "ours", {1e-4, 0.2});
  r.Add("accel_turn_rad", &p.accel_turn_rad, "rad", "largest change of the turn between steps", "ours", {1e-4, 1.5});
  r.Add("yaw_feedback", &p.yaw_feedback, "1/step", "share of the heading lost (gyro) added to the next step's turn",
        "ours, 0.5 after live turning runs on rcssserver3d 0.7.2 sync mode (docs/motion.md)", {0, 2});
  r.Add("max_yaw_correction_rad", &p.max_yaw_correction_rad, "rad", "most the heading controller adds to a step's turn",
        "ours", {0, 1});
  r.Add("cycle_s", &p.cycle_s, "s", "control cycle", "SimSpark SetSimStep(0.02) (simspark-facts.md 2.1)", {0.001, 1});
}

Walk::Walk(const NaoModel& model, const WalkParams& p)
    : model_(model), p_(p), neutral_{NeutralFoot(model.leg(Side::kLeft)), NeutralFoot(model.leg(Side::kRight))} {
  // start from the crouched stance, solved from straight legs
  for (Side s : {Side::kLeft, Side::kRight}) q_[Index(s)] = LegInverse(model_.leg(s), Target(s), LegAngles{}).q;
}

// A foot's nominal place (x, y) in the torso frame, before the lean.
static Vec2 Nominal(const FootPose& neutral, const WalkParams& p, Side s) {
  return {neutral.ankle.x() + p.foot_x_m, neutral.ankle.y() + Sign(s) * 0.5 * p.foot_gap_m};
}

FootPose Walk::Target(Side s) const {
  const FootPlan& f = feet_[Index(s)];
  const FootPose& n = neutral_[Index(s)];
  const Vec2 nom = Nominal(n, p_, s);
  // the torso over the support foot, on an inverted pendulum's cosh-shaped
  // path: both feet shift the other way; zero at each step's ends
  double sway = 0;
  if (!standing_) {
    const double half = 0.5 * std::sqrt(kGravity / p_.pendulum_height_m) * p_.step_period_s;
    const double u = std::sqrt(kGravity / p_.pendulum_height_m) * p_.step_period_s * (std::min(phase_, 1.0) - 0.5);
    sway = -Sign(support_) * p_.sway_m * (std::cosh(half) - std::cosh(u)) / (std::cosh(half) - 1.0);
  }
  const Eigen::Vector3d level(nom.x + f.x, nom.y + f.y + sway, n.ankle.z() + p_.crouch_m + f.lift);
  // the torso leaned forward: the level frame's points seen from the pitched torso
  const Eigen::Matrix3d lean = Eigen::AngleAxisd(-p_.torso_pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  FootPose t;
  t.ankle = lean * level;
  t.rotation = lean * Eigen::AngleAxisd(f.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

void Walk::StartStep(const WalkRequest& r) {
  const double T = p_.step_period_s;
  // the request as steps, within the limits, then within the acceleration limits of the last step
  double tx = std::clamp(r.vx_mps * T, -p_.max_step_back_m, p_.max_step_x_m);
  double ty = std::clamp(r.vy_mps * T, -p_.max_step_y_m, p_.max_step_y_m);
  double tt = std::clamp(r.omega_rps * T, -p_.max_turn_rad, p_.max_turn_rad);
  // forward, sideways and turning at their limits together: scaled down along the step's own direction
  const auto share = [](double v, double limit) { return limit > 0 ? v / limit : 0.0; };
  const double sx = share(tx, tx >= 0 ? p_.max_step_x_m : p_.max_step_back_m), sy = share(ty, p_.max_step_y_m),
               st = share(tt, p_.max_turn_rad);
  const double combined = std::sqrt(sx * sx + sy * sy + st * st);
  if (combined > p_.max_combined) {  // max_combined > 0 (Validate)
    const double k = p_.max_combined / combined;
    tx *= k;
    ty *= k;
    tt *= k;
  }
  smoothed_ = {Toward(smoothed_.dx_m, tx, p_.accel_x_m), Toward(smoothed_.dy_m, ty, p_.accel_y_m),
               Toward(smoothed_.dtheta_rad, tt, p_.accel_turn_rad)};
  // the heading lost so far, won back over the coming steps
  const double correction =
      std::clamp(p_.yaw_feedback * yaw_error_rad_, -p_.max_yaw_correction_rad, p_.max_yaw_correction_rad);
  WalkOdometry d = smoothed_;
  d.dtheta_rad += correction;
  // nothing asked and the feet together: stand
  if (Zero(smoothed_) && std::abs(correction) < 1e-3 && AtRest(feet_[0]) && AtRest(feet_[1])) {
    standing_ = true;
    phase_ = 1.0;
    step_ = smoothed_ = {};
    feet_ = {};
    yaw_error_rad_ = 0;
    return;
  }
  if (standing_) {
    // the first step swings the foot on the side the body goes (or turns) to
    const double lead = std::abs(d.dy_m) > kStill ? d.dy_m : d.dtheta_rad;
    support_ = lead < 0 ? Side::kLeft : Side::kRight;
    standing_ = false;
  } else {
    support_ = Other(support_);
  }
  const Side swing = Other(support_);
  // the support foot is carried in (sideways) or turned by -Δ: keep it
  // from crossing the other leg and from turning in
  const FootPlan& su = feet_[Index(support_)];
  if (support_ == Side::kLeft) {
    d.dy_m = std::min(d.dy_m, su.y + kMaxInwardM);
    d.dtheta_rad = std::min(d.dtheta_rad, su.yaw);
  } else {
    d.dy_m = std::max(d.dy_m, su.y - kMaxInwardM);
    d.dtheta_rad = std::max(d.dtheta_rad, su.yaw);
  }
  step_ = d;
  start_ = feet_;
  // the support foot stays where it is in the world: Δ^-1 in the torso frame
  const Vec2 nom = Nominal(neutral_[Index(support_)], p_, support_);
  const Pose2 s0{{nom.x + su.x, nom.y + su.y}, su.yaw};
  const Pose2 s1 = Compose(Inverse(Partial(d, 1.0)), s0);
  end_[Index(support_)] = {s1.p.x - nom.x, s1.p.y - nom.y, s1.theta, 0.0};
  // the swing foot: half a step ahead; out to the side and turned out when
  // the body goes or turns its way, else back to its nominal place
  FootPlan& sw = end_[Index(swing)];
  const bool left = swing == Side::kLeft;
  sw.x = 0.5 * d.dx_m;
  sw.y = left ? std::max(d.dy_m, 0.0) : std::min(d.dy_m, 0.0);
  sw.yaw = left ? std::max(d.dtheta_rad, 0.0) : std::min(d.dtheta_rad, 0.0);
  sw.lift = 0.0;
  phase_ = 0.0;
}

void Walk::SolveLegs() {
  ik_ok_ = true;
  for (Side s : {Side::kLeft, Side::kRight}) {
    const IkResult r = LegInverse(model_.leg(s), Target(s), q_[Index(s)]);
    q_[Index(s)] = r.q;
    ik_ok_ = ik_ok_ && r.converged;
  }
}

void Walk::Step(const WalkRequest& request, const BodySensors* sensed) {
  odo_ = {};
  const bool asked = std::abs(request.vx_mps) + std::abs(request.vy_mps) + std::abs(request.omega_rps) > kStill;
  if (standing_ && !asked) return;  // the stance's joints are solved already
  if (phase_ >= 1.0 - 1e-9) {
    StartStep(request);
    if (standing_) {
      SolveLegs();
      return;
    }
  }
  const Side swing = Other(support_);
  const FootPlan& s0 = start_[Index(support_)];
  const Vec2 nom = Nominal(neutral_[Index(support_)], p_, support_);
  const Pose2 origin{{nom.x + s0.x, nom.y + s0.y}, s0.yaw};
  const Pose2 before = Compose(Inverse(Partial(step_, phase_)), origin);
  phase_ = std::min(1.0, phase_ + p_.cycle_s / p_.step_period_s);
  // the support foot, fixed in the world, as the body moves by Δ(φ)
  const Pose2 after = Compose(Inverse(Partial(step_, phase_)), origin);
  feet_[Index(support_)] = {after.p.x - nom.x, after.p.y - nom.y, after.theta, 0.0};
  // the swing foot on a smooth path, lifted in the middle
  FootPlan& sw = feet_[Index(swing)];
  const FootPlan& w0 = start_[Index(swing)];
  const FootPlan& w1 = end_[Index(swing)];
  const double e = 0.5 * (1.0 - std::cos(kPi * phase_));
  sw.x = w0.x + (w1.x - w0.x) * e;
  sw.y = w0.y + (w1.y - w0.y) * e;
  sw.yaw = w0.yaw + (w1.yaw - w0.yaw) * e;
  sw.lift = p_.step_height_m * std::sin(kPi * phase_);
  // the body's motion this cycle: the world holds the support foot, so
  // body_after = body_before ∘ before ∘ after^-1
  const Pose2 moved = Compose(before, Inverse(after));
  odo_ = {moved.p.x, moved.p.y, moved.theta};
  if (sensed) {
    // the turn the gyro measured replaces the planned one; the shortfall
    // against the request (without the correction) is corrected
    const double measured = sensed->gyro_rps.z() * p_.cycle_s;
    const double asked_turn = smoothed_.dtheta_rad * p_.cycle_s / p_.step_period_s;
    yaw_error_rad_ = std::clamp(yaw_error_rad_ + asked_turn - measured, -0.5, 0.5);
    odo_.dtheta_rad = measured;
  }
  SolveLegs();
}

}  // namespace ka::motion
