#include "agent/skills.h"

#include <algorithm>
#include <cmath>

namespace ka::agent {

Status SkillParams::Validate() const { return Status::Ok(); }

void Describe(SkillParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "skill");
  r.Add("head_gain", &p.head_gain, "1/s", "neck speed per rad of pointing error", "ours", {0, 100});
  r.Add("head_search_speed_rps", &p.head_search_speed_rps, "rad/s", "neck sweep speed while searching", "ours", {0, 10});
  r.Add("head_search_yaw_rad", &p.head_search_yaw_rad, "rad", "neck sweep amplitude", "ours; neck limit 2.09 rad (simspark-facts.md 5)", {0, 2.1});
  r.Add("head_lost_after_s", &p.head_lost_after_s, "s", "unseen this long, the ball counts as lost", "ours", {0, 100});
  r.Add("head_pitch_rad", &p.head_pitch_rad, "rad", "neck pitch while searching", "ours", {-0.79, 0.79});
  r.Add("glance_interval_s", &p.glance_interval_s, "s", "how often the head glances at a landmark", "ours: 2011 agents scanned for flags", {0.1, 1e4});
  r.Add("glance_dwell_s", &p.glance_dwell_s, "s", "time the camera rests on the landmark", "ours: at least one 60 ms frame", {0, 10});
  r.Add("glance_timeout_s", &p.glance_timeout_s, "s", "a glance is abandoned after this long", "ours", {0.05, 10});
  r.Add("glance_min_offset_rad", &p.glance_min_offset_rad, "rad", "landmarks this close to the ball's direction are seen anyway", "ours: cone +-60 deg", {0, 3.2});
  r.Add("walk_gain", &p.walk_gain, "1/s", "walk speed per metre near the target", "ours", {0, 100});
  r.Add("turn_gain", &p.turn_gain, "1/s", "turn rate per rad of heading error", "ours", {0, 100});
  r.Add("face_target_beyond_m", &p.face_target_beyond_m, "m", "farther, the robot faces where it walks", "ours", {0, 100});
  r.Add("kick_behind_m", &p.kick_behind_m, "m", "ball ahead of the torso when kicking", "the live kick's kick.ball_x_m, so that both worlds line up alike (docs/calibration.md); was 0.16, ours", {0, 1});
  r.Add("kick_foot_y_m", &p.kick_foot_y_m, "m", "ball lateral offset in front of the kicking foot", "Nao hip offset; the live kick's kick.ball_y_m", {0, 0.5});
  r.Add("kick_tol_x_m", &p.kick_tol_x_m, "m", "alignment tolerance along the kick", "the live kick's kick.zone_half_x_m (docs/calibration.md); was 0.04, ours", {0, 1});
  r.Add("kick_tol_y_m", &p.kick_tol_y_m, "m", "lateral alignment tolerance", "the live kick's kick.zone_half_y_m (docs/calibration.md); was 0.025, ours", {0, 1});
  r.Add("kick_tol_heading_rad", &p.kick_tol_heading_rad, "rad", "heading tolerance", "ours", {0, 3.2});
  r.Add("kick_fresh_s", &p.kick_fresh_s, "s", "kick only on a ball seen this recently", "ours", {0, 100});
  r.Add("circle_radius_m", &p.circle_radius_m, "m", "distance kept from the ball while walking around it", "ours", {0, 5});
}

static void PointHead(const sim::Percepts& per, const SkillParams& p, double yaw, double pitch, sim::Command* cmd) {
  cmd->neck_yaw_speed_rps = p.head_gain * (yaw - per.neck_yaw_rad);
  cmd->neck_pitch_speed_rps = p.head_gain * (pitch - per.neck_pitch_rad);
}

// Neck angles that centre a torso-frame ground point in the camera.
static void AnglesTo(const WorldModel& wm, Vec2 local, double z, double* yaw, double* pitch) {
  *yaw = std::clamp(Heading(local), -2.0, 2.0);
  const double cam_h = wm.camera().origin.z;
  *pitch = std::clamp(Atan2(z - cam_h, std::max(Norm(local), 0.15)), -0.78, 0.78);
}

void LookAt(const WorldModel& wm, const SkillParams& p, const sim::Percepts& per, Vec2 target, sim::Command* cmd) {
  double yaw, pitch;
  AnglesTo(wm, ToLocal(wm.self(), target), 0.3, &yaw, &pitch);
  PointHead(per, p, yaw, pitch, cmd);
}

void TrackBallWithHead(const WorldModel& wm, const SkillParams& p, const sim::Percepts& per, sim::Command* cmd) {
  // a ball seen lately, or heard from a teammate lately: look where it is believed to be
  if (wm.ball_known() && wm.time_since_ball_informed() < p.head_lost_after_s) {
    double yaw, pitch;
    AnglesTo(wm, wm.ball_local(), 0.042, &yaw, &pitch);
    PointHead(per, p, yaw, pitch, cmd);
    return;
  }
  // sweep: a triangle wave of the neck yaw, from the side where the ball was last believed
  const double period = 4 * p.head_search_yaw_rad / p.head_search_speed_rps;
  const double lost_for = wm.time_since_ball_seen() - p.head_lost_after_s;
  double phase = std::fmod(std::max(lost_for, 0.0) / period + 0.25, 1.0);
  if (wm.ball_known() && wm.ball_local().y < 0) phase = std::fmod(phase + 0.5, 1.0);
  const double tri = phase < 0.5 ? -1 + 4 * phase : 3 - 4 * phase;
  PointHead(per, p, tri * p.head_search_yaw_rad, p.head_pitch_rad, cmd);
}

std::optional<Vec2> HeadController::ChooseLandmark(const WorldModel& wm) const {
  // the landmark the neck can reach that is off the ball's line of sight but nearest to it
  const double ball_dir = wm.ball_known() ? Heading(wm.ball_local()) : 0.0;
  std::optional<Vec2> best;
  double best_cost = 1e9;
  for (const Vec3& l : wm.field().landmarks) {
    const Vec2 local = ToLocal(wm.self(), {l.x, l.y});
    const double dir = Heading(local);
    const double off = std::abs(NormalizeAngle(dir - ball_dir));
    if (std::abs(dir) > p_.head_search_yaw_rad || off < p_.glance_min_offset_rad) continue;
    // only landmarks the localizer will use
    if (Norm(local) > wm.config().localizer.max_landmark_distance_m) continue;
    if (off < best_cost) best_cost = off, best = Vec2{l.x, l.y};
  }
  return best;
}

void HeadController::GlanceAt(double now_s, Vec2 target) {
  if (glancing()) return;
  glance_start_s_ = now_s;
  on_target_s_ = -1;
  target_ = target;
}

void HeadController::Control(const WorldModel& wm, const sim::Percepts& per, bool allow_glance, sim::Command* cmd) {
  const double now = wm.time_s();
  // start a glance when it is time, the behaviour allows it and the ball is under control
  if (!glancing() && allow_glance && now - last_glance_s_ > p_.glance_interval_s && wm.ball_known() &&
      wm.time_since_ball_seen() < 0.2) {
    if (auto l = ChooseLandmark(wm)) GlanceAt(now, *l);
    else last_glance_s_ = now;
  }
  if (glancing()) {
    // look at the target; end after it rested there for the dwell time, or on timeout
    const Vec2 local = ToLocal(wm.self(), target_);
    const bool on = std::abs(NormalizeAngle(Heading(local) - per.neck_yaw_rad)) < 0.15;
    if (on && on_target_s_ < 0) on_target_s_ = now;
    const bool done = (on_target_s_ >= 0 && now - on_target_s_ >= p_.glance_dwell_s) ||
                      now - glance_start_s_ > p_.glance_timeout_s;
    if (!done) {
      LookAt(wm, p_, per, target_, cmd);
      return;
    }
    glance_start_s_ = -1;
    last_glance_s_ = now;
  }
  TrackBallWithHead(wm, p_, per, cmd);
}

sim::WalkCommand WalkTo(const WorldModel& wm, const SkillParams& p, Vec2 target, std::optional<double> heading) {
  const Pose2& me = wm.self();
  const Vec2 local = ToLocal(me, target);
  const double dist = Norm(local);
  sim::WalkCommand w;
  // far away: face the target and walk forwards
  if (dist > p.face_target_beyond_m || !heading) {
    const double err = Heading(local);
    w.omega_rps = p.turn_gain * err;
    double serr, cerr;
    SinCos(err, &serr, &cerr);
    const double v = std::min(1.0, p.walk_gain * dist) * std::max(0.0, cerr);
    w.vx_mps = v * 10;  // the walk engine clamps to its limits
    w.vy_mps = serr * std::min(1.0, p.walk_gain * dist) * 0.5;
    if (dist < 0.02) w = {};
    return w;
  }
  // near: walk omnidirectionally and turn to the wanted heading
  w.vx_mps = p.walk_gain * local.x;
  w.vy_mps = p.walk_gain * local.y;
  w.omega_rps = p.turn_gain * NormalizeAngle(*heading - me.theta);
  return w;
}

KickPlan PlanKick(const WorldModel& wm, const SkillParams& p, Vec2 aim) {
  KickPlan plan;
  const Vec2 ball = wm.ball();
  const double dir = Heading(aim - ball);
  // stand behind the ball, with the ball in front of the right foot
  plan.kick_pose.theta = dir;
  plan.kick_pose.p = ball - Rotate(Vec2{p.kick_behind_m, -p.kick_foot_y_m}, dir);
  const Pose2& me = wm.self();
  const Vec2 err = ToLocal(plan.kick_pose, me.p);
  const double herr = NormalizeAngle(me.theta - dir);
  plan.aligned = std::abs(err.x) < p.kick_tol_x_m && std::abs(err.y) < p.kick_tol_y_m &&
                 std::abs(herr) < p.kick_tol_heading_rad && wm.time_since_ball_seen() < p.kick_fresh_s;
  // on the wrong side of the ball: walk around it at a safe distance first
  const Vec2 rel = Rotate(me.p - ball, -dir);  // ball frame, +x towards the aim
  if (rel.x > -0.1 && Norm(rel) < p.circle_radius_m + 0.3) {
    const double side = rel.y >= 0 ? 1.0 : -1.0;
    const double ang = Heading(rel) + side * 0.9;
    const Vec2 via = ball + Rotate(FromPolar(p.circle_radius_m, ang), dir);
    plan.walk = WalkTo(wm, p, via, dir);
    return plan;
  }
  plan.walk = WalkTo(wm, p, plan.kick_pose.p, dir);
  return plan;
}

}  // namespace ka::agent
