#include "motion/kick.h"

#include <cmath>
#include <utility>

#include "motion/getup.h"

namespace ka::motion {

Status KickParams::Validate() const {
  if (!(time_scale > 0 && zone_half_x_m >= 0 && zone_half_y_m >= 0 && ball_x_m > 0))
    return Status::Error("kick.time_scale and kick.ball_x_m must be positive, the zone's half sizes non-negative");
  return Status::Ok();
}

void Describe(KickParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "kick");
  r.Add("ball_x_m", &p.ball_x_m, "m", "ball centre ahead of the torso centre for a kick", "ours, measured on rcssserver3d 0.7.2, docs/motion.md", {0, 0.5});
  r.Add("ball_y_m", &p.ball_y_m, "m", "ball centre to the kicking foot's side of the torso centre", "ours, measured on rcssserver3d 0.7.2, docs/motion.md", {-0.2, 0.3});
  r.Add("zone_half_x_m", &p.zone_half_x_m, "m", "half-depth of the kick zone", "ours, measured (docs/motion.md)", {0, 0.2});
  r.Add("zone_half_y_m", &p.zone_half_y_m, "m", "half-width of the kick zone", "ours, measured (docs/motion.md)", {0, 0.2});
  r.Add("shift_roll_deg", &p.shift_roll_deg, "deg", "hip and ankle roll putting the torso over the support foot", "ours, measured on rcssserver3d 0.7.2, docs/motion.md", {0, 30});
  r.Add("windup_hip_deg", &p.windup_hip_deg, "deg", "kicking hip pitch with the foot lifted before the swing", "ours, measured on rcssserver3d 0.7.2, docs/motion.md", {-25, 60});
  r.Add("swing_hip_deg", &p.swing_hip_deg, "deg", "kicking hip pitch at the swing's end", "ours, measured on rcssserver3d 0.7.2, docs/motion.md", {0, 100});
  r.Add("time_scale", &p.time_scale, "", "kick frames' times multiplied by this (not the swing's)", "ours", {0.2, 5});
}

bool KickZone::Contains(double x, double y) const { return std::abs(x - x_m) <= half_x_m && std::abs(y - y_m) <= half_y_m; }

KickZone ZoneFor(Side foot, const KickParams& p) {
  const double side = foot == Side::kLeft ? 1.0 : -1.0;
  return {p.ball_x_m, side * p.ball_y_m, p.zone_half_x_m, p.zone_half_y_m};
}

KeyframeMotion KickMotion(Side foot, const KickParams& p) {
  KeyframeMotion m{foot == Side::kLeft ? "kick_left" : "kick_right", "ours, measured on rcssserver3d 0.7.2 (docs/motion.md)", {}};
  const PoseDeg stand = StandPose();
  // written for the right foot kicking, the left supporting; mirrored for the left
  auto pose = [&](const LegDeg& support, const LegDeg& kicking) {
    PoseDeg q = stand;
    q.left_arm.shoulder_roll = q.right_arm.shoulder_roll = 25;  // arms out a little for balance
    q.left_leg = foot == Side::kRight ? support : kicking;
    q.right_leg = foot == Side::kRight ? kicking : support;
    return q;
  };
  const double r = p.shift_roll_deg;
  const LegDeg bent = stand.left_leg;
  // the torso over the support foot: both legs tilt towards the kicking side
  LegDeg support = bent, kicking = bent;
  support.hip_roll = -r;
  support.ankle_roll = r;
  kicking.hip_roll = r;
  kicking.ankle_roll = -r;
  const double ts = p.time_scale;
  m.frames.push_back({pose(support, kicking), 0.4 * ts, 0.3 * ts});
  // the kicking foot lifted behind: the thigh where it was, the shank folded back
  LegDeg lifted = kicking;
  lifted.hip_pitch = p.windup_hip_deg;
  lifted.knee = -70;
  lifted.ankle_pitch = 35;
  m.frames.push_back({pose(support, lifted), 0.3 * ts, 0.2 * ts});
  // the swing through the ball, hip and knee together as fast as the joints go
  // (0.1 s asks more than 6.14 rad/s, nao-motion-facts.md 1.6: both saturate)
  LegDeg through = kicking;
  through.hip_pitch = p.swing_hip_deg;
  through.knee = -5;
  through.ankle_pitch = -10;
  m.frames.push_back({pose(support, through), 0.1, 0.15});
  // the leg folded back slowly, the foot put down beside the other, then the stand
  m.frames.push_back({pose(support, lifted), 0.5 * ts, 0.1 * ts});
  m.frames.push_back({pose(support, kicking), 0.4 * ts, 0.2 * ts});
  m.frames.push_back({stand, 0.4 * ts, 0.3 * ts});
  return m;
}

Kick::Kick(const NaoModel& model, const KickParams& p, double cycle_s)
    : model_(model), p_(p), cycle_s_(cycle_s), player_(model, KickMotion(Side::kRight, p), cycle_s) {}

void Kick::Start(const BodySensors& sensed, const BodyPose& last_targets) {
  player_ = KeyframePlayer(model_, KickMotion(request_.foot, p_), cycle_s_);
  player_.Start(sensed, last_targets);
}

bool Kick::Step(const BodySensors& sensed, BodyPose* targets) { return player_.Step(sensed, targets); }

double Kick::nominal_s() const { return player_.motion().nominal_s(); }

}  // namespace ka::motion
