// Low-level skills shared by the default soccer behaviour and keepaway:
// head control, walking to a pose, and lining up and kicking. Each acts only
// on the agent's world model.
#pragma once

#include <optional>

#include "agent/world_model.h"
#include "core/params.h"
#include "sim/io/command.h"

namespace ka::agent {

struct SkillParams {
  // head
  double head_gain = 8.0;             // 1/s, neck speed per rad of pointing error, ours
  double head_search_speed_rps = 2.5; // rad/s, neck sweep speed when the ball is lost, ours
  double head_search_yaw_rad = 1.9;   // rad, sweep amplitude (neck limit 2.09, simspark-facts.md 5), ours
  double head_lost_after_s = 0.6;     // s, the ball counts as lost when unseen this long, ours
  double head_pitch_rad = -0.45;      // rad, neck pitch while searching, ours
  double glance_interval_s = 2.0;     // s, how often the head leaves the ball to look at a landmark, ours: 2011 agents scanned for flags to localize
  double glance_dwell_s = 0.1;        // s, time the camera rests on the landmark (at least one 60 ms frame), ours
  double glance_timeout_s = 0.8;      // s, a glance is abandoned after this long, ours
  double glance_min_offset_rad = 0.9; // rad, landmarks this close to the ball's direction are seen anyway (cone +-60 deg), ours
  // walking
  double walk_gain = 1.5;             // 1/s, walk speed per metre of remaining distance near the target, ours
  double turn_gain = 2.5;             // 1/s, turn rate per rad of heading error, ours
  double face_target_beyond_m = 0.6;  // m, farther than this the robot turns to face where it walks, ours
  // kicking
  double kick_behind_m = 0.20;        // m, ball centre ahead of the torso when kicking: the live kick's kick.ball_x_m (was 0.16, ours)
  double kick_foot_y_m = 0.055;       // m, ball lateral offset: in front of the kicking foot (Nao hip offset), the live kick's kick.ball_y_m
  double kick_tol_x_m = 0.02;         // m, alignment tolerance along the kick: the live kick's kick.zone_half_x_m (was 0.04, ours)
  double kick_tol_y_m = 0.02;         // m, lateral alignment tolerance: kick.zone_half_y_m (was 0.025, ours)
  double kick_tol_heading_rad = 0.15; // rad, heading tolerance (~9 deg), ours
  double kick_fresh_s = 0.25;         // s, kick only on a ball seen this recently, ours
  double circle_radius_m = 0.35;      // m, distance kept from the ball while walking around it, ours
  Status Validate() const;
};
void Describe(SkillParams& p, ParamRegistry& r);

// Neck speeds that keep the ball in view, or sweep for it when lost (the
// sweep's phase runs from the moment the ball counted as lost).
void TrackBallWithHead(const WorldModel& wm, const SkillParams& p, const sim::Percepts& percepts, sim::Command* cmd);
// Neck speeds that point the camera at a field point.
void LookAt(const WorldModel& wm, const SkillParams& p, const sim::Percepts& percepts, Vec2 target, sim::Command* cmd);

// The head: the ball in view, with a glance at a landmark now and then
// (with a 120 degree cone, what the agent does not look at it does not see;
// localization needs landmarks).
class HeadController {
 public:
  explicit HeadController(const SkillParams& p) : p_(p) {}
  // Sets the neck speeds. `allow_glance` says whether the behaviour can
  // spare the ball now; `field` gives the landmarks to glance at.
  void Control(const WorldModel& wm, const sim::Percepts& per, bool allow_glance, sim::Command* cmd);
  // Glances at `target` (field frame) now, if not already glancing.
  void GlanceAt(double now_s, Vec2 target);
  bool glancing() const { return glance_start_s_ >= 0; }

 private:
  std::optional<Vec2> ChooseLandmark(const WorldModel& wm) const;
  SkillParams p_;
  double last_glance_s_ = 0;
  double glance_start_s_ = -1;
  double on_target_s_ = -1;
  Vec2 target_;
};

// Walk command towards `target` (field frame); when `heading` is given, the
// robot arrives facing it.
sim::WalkCommand WalkTo(const WorldModel& wm, const SkillParams& p, Vec2 target, std::optional<double> heading);

// The pose from which a right-foot kick sends the ball towards `aim` (field
// frame), and a walk command that gets there without running into the ball.
struct KickPlan {
  Pose2 kick_pose;   // where the torso should stand
  bool aligned = false;  // within tolerance: kick now
  sim::WalkCommand walk;
};
KickPlan PlanKick(const WorldModel& wm, const SkillParams& p, Vec2 aim);

}  // namespace ka::agent
