// The keepers' skills of the paper's Section IV-B, hand-coded for a humanoid:
// GOTO-BALL, HOLD-BALL, PASS-BALL(k) and GET-OPEN. Each acts only on the
// agent's world model (its own ball estimate and self-localization) and on
// the other players' positions as the agent last saw them.
#pragma once

#include <optional>
#include <span>

#include "agent/skills.h"
#include "agent/world_model.h"
#include "core/params.h"
#include "geometry/geometry.h"
#include "sim/io/command.h"

namespace ka::keepaway {

struct KeeperSkillParams {
  // possession and roles
  double possession_distance_m = 0.5;  // m, a keeper nearest to a ball believed this close is in possession and decides, ours
  double lose_distance_m = 0.9;        // m, a running action is abandoned when the believed ball gets this far, ours
  double walk_speed_mps = 0.6;         // m/s, speed used to estimate who is fastest to the ball, ours (robot walk 0.7 m/s)
  double turn_speed_rps = 1.4;         // rad/s, turn rate used in that estimate, ours (robot turn 1.6 rad/s)
  double intercept_horizon_s = 3.0;    // s, longest look-ahead when predicting where a rolling ball is met, ours
  double rolling_decay_per_s = 1.0616; // 1/s, the agent's model of the rolling ball (simspark-measured.md)
  // GOTO-BALL and HOLD-BALL
  double goto_stop_m = 0.2;            // m, GOTO-BALL stops with the torso this far short of the ball, ours
  double hold_distance_m = 0.2;        // m, torso-to-ball distance while holding, ours (body 0.10 + ball 0.042 + gap)
  double hold_circle_m = 0.35;         // m, radius kept while walking around the ball to get between it and the taker, ours
  double hold_lead_s = 0.4;            // s, HOLD-BALL stays at where a rolling ball will be this much later, ours
  double hold_max_step_rad = 0.7;      // rad, largest angle around the ball covered per via point, ours
  // PASS-BALL(k)
  double pass_distance_gain = 1.15;    // 1, kick distance asked per metre to the receiver, ours: the kick model falls short on average
  double pass_min_distance_m = 1.0;    // m, shortest kick asked, ours
  double pass_recover_s = 1.2;         // s, after a kick the passer leaves the ball to the receiver this long, ours
  // GET-OPEN (SPAR-style, keepaway-facts.md 1.4 and 1.13)
  int getopen_grid = 6;                // 1, candidate points per axis, ours (2D: 5)
  double getopen_border_m = 0.7;       // m, candidates keep this far inside the region, ours (2D: 15 % border)
  double getopen_lane_rad = 0.35;      // rad, no taker may be this close to the pass line from the ball, ours (2D cone 0.3)
  double getopen_min_pass_m = 1.5;     // m, candidates nearer the ball are not worth a pass, ours
  double getopen_max_pass_m = 4.5;     // m, candidates farther than the kick reaches are skipped, ours (robot kick 5 m)
  double getopen_w_taker = 1.0;        // 1, weight of the distance to the nearest taker (repulsion), ours
  double getopen_w_team = 0.5;         // 1, weight of the distance to the nearest other receiver (repulsion), ours
  double getopen_w_walk = 0.4;         // 1, weight of the walking distance (reachability), ours
  double getopen_period_s = 0.2;       // s, how often the GET-OPEN target is re-chosen, ours
  double getopen_hysteresis_m = 0.3;   // 1 (score units), a new target must beat the current one by this much, ours
  // head: glances at teammates and takers (the 120 degree cone shows only what the agent looks at)
  double glance_interval_s = 0.8;      // s, how often the head leaves the ball for a player or a landmark, ours
  double glance_max_ball_speed_mps = 0.5;  // m/s, no glances while the ball is believed to roll faster, ours
  int glances_per_landmark = 3;        // 1, every this many glances one goes to a landmark for self-localization, ours
  double glance_reach_rad = 2.1;       // rad, players farther round than this are not glanced at, ours (the head's yaw is clamped at 2.0 rad, agent skill.head_max_yaw)
  // memory and search
  double fresh_player_s = 2.0;         // s, teammates seen this recently count when judging possession and speed, ours
  double lost_ball_s = 3.0;            // s, a ball neither seen nor heard for this long is searched for, ours (the paper's 3 s fallback timeout)
  double search_turn_rps = 0.8;        // rad/s, the turn in place while searching, ours (half the robot's 1.6 rad/s)
  double fastest_margin_s = 0.1;       // s, a teammate counts as faster to the ball only by this much (ties to the lower index), ours
  double glance_fresh_ball_s = 0.3;    // s, glances start only with the ball seen this recently, ours
  double landmark_reach_rad = 1.9;     // rad, landmarks farther round than this are not glanced at, ours (inside glance_reach_rad)
  double kick_start_timeout_s = 0.2;   // s, a kick whose motion has not started by then counts as over, ours
  double goto_glance_min_m = 0.8;      // m, GOTO-BALL glances only with the ball farther than this, ours
  double taker_glance_min_m = 1.0;     // m, the taker glances only with the ball farther than this, ours
  Status Validate() const;
};
void Describe(KeeperSkillParams& p, ParamRegistry& r);

// Where the agent believes a player is.
struct PlayerView {
  bool known = false;
  Vec2 pos;
  double time_s = -1e9;  // when last seen
};

// The agent's beliefs of one cycle that the skills use many times, taken
// from the world model once (each world-model query transforms frames).
struct Beliefs {
  Pose2 self;
  Vec2 ball;       // field frame
  Vec2 ball_vel;   // field frame
};
Beliefs TakeBeliefs(const agent::WorldModel& wm);

// The ball predicted `t_s` ahead from the agent's estimate (rolling decay).
Vec2 PredictBall(const Beliefs& b, const KeeperSkillParams& p, double t_s);
// Seconds a robot at `pose` needs to reach `target` (walk plus turn).
double TimeToReach(const Pose2& pose, Vec2 target, const KeeperSkillParams& p);
// Where the agent meets the (possibly rolling) ball, by its own estimate.
Vec2 InterceptPoint(const Beliefs& b, const KeeperSkillParams& p);

// GOTO-BALL: walk straight to `intercept` (InterceptPoint), arriving facing it.
sim::WalkCommand GotoBall(const agent::WorldModel& wm, const agent::SkillParams& sp, const KeeperSkillParams& p,
                          Vec2 intercept);

// HOLD-BALL: stay at the ball, between it and the nearest taker (walking
// around the ball at a distance when on the wrong side); facing the ball.
// Without a known taker it stays at the ball.
sim::WalkCommand HoldBall(const agent::WorldModel& wm, const agent::SkillParams& sp, const KeeperSkillParams& p,
                          Vec2 ball, std::optional<Vec2> nearest_taker);

// PASS-BALL(k): walk around the ball and turn until lined up for `receiver`,
// then kick. Returns the walk, and the kick when it is time for it.
struct PassStep {
  sim::WalkCommand walk;
  std::optional<sim::KickCommand> kick;
};
PassStep PassBall(const agent::WorldModel& wm, const agent::SkillParams& sp, const KeeperSkillParams& p,
                  Vec2 receiver);

// GET-OPEN: the best point of a grid inside the region: far from takers and
// other receivers, near enough to walk to, with an open pass lane from the
// ball and within the kick's reach. `current` is the target chosen last
// cycle (hysteresis); returns the point (or the region centre when no point
// qualifies).
struct GetOpenInput {
  Vec2 ball;                     // believed
  Pose2 self;
  std::span<const Vec2> takers;  // believed positions of the takers
  std::span<const Vec2> others;  // believed positions of the other receivers (not the ball holder)
  double half_length_m = 3, half_width_m = 3;
  std::optional<Vec2> current;
};
Vec2 GetOpenTarget(const GetOpenInput& in, const KeeperSkillParams& p);
// Walks to the GET-OPEN target facing the ball.
sim::WalkCommand GetOpen(const agent::WorldModel& wm, const agent::SkillParams& sp, Vec2 ball, Vec2 target);

}  // namespace ka::keepaway
