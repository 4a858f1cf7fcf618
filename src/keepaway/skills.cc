#include "keepaway/skills.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ka::keepaway {

namespace {
// distance by sqrt: std::hypot (geometry's Norm) is several times slower, and these run many times a cycle
double Dist(Vec2 a, Vec2 b) { return std::sqrt(SquaredNorm(a - b)); }
}  // namespace

Status KeeperSkillParams::Validate() const {
  if (getopen_grid < 1) return Status::Error("keepaway.skill.getopen_grid must be at least 1");
  if (possession_distance_m >= lose_distance_m)
    return Status::Error("keepaway.skill.possession_distance_m must be below keepaway.skill.lose_distance_m");
  if (getopen_min_pass_m >= getopen_max_pass_m)
    return Status::Error("keepaway.skill.getopen_min_pass_m must be below keepaway.skill.getopen_max_pass_m");
  if (glances_per_landmark < 1) return Status::Error("keepaway.skill.glances_per_landmark must be at least 1");
  return Status::Ok();
}

void Describe(KeeperSkillParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "skill");
  const Range dist{0, 100}, pos{1e-3, 100};
  r.Add("possession_distance_m", &p.possession_distance_m, "m", "the keeper nearest a ball this close is in possession and decides", "ours", pos);
  r.Add("lose_distance_m", &p.lose_distance_m, "m", "a running action is abandoned when the believed ball is this far", "ours", pos);
  r.Add("walk_speed_mps", &p.walk_speed_mps, "m/s", "walk speed assumed when judging who is fastest to the ball", "ours (robot walk 0.7 m/s)", {0.01, 10});
  r.Add("turn_speed_rps", &p.turn_speed_rps, "rad/s", "turn rate assumed in that judgement", "ours (robot turn 1.6 rad/s)", {0.01, 20});
  r.Add("intercept_horizon_s", &p.intercept_horizon_s, "s", "longest look-ahead when predicting where a rolling ball is met", "ours", {0, 60});
  r.Add("rolling_decay_per_s", &p.rolling_decay_per_s, "1/s", "the agent's model of the rolling ball's speed decay", "simspark-measured.md", {0, 100});
  r.Add("goto_stop_m", &p.goto_stop_m, "m", "GOTO-BALL stops with the torso this far short of the ball", "ours", dist);
  r.Add("hold_distance_m", &p.hold_distance_m, "m", "torso-to-ball distance while holding", "ours: body 0.10 + ball 0.042 + gap", dist);
  r.Add("hold_circle_m", &p.hold_circle_m, "m", "radius kept while walking around the ball when holding", "ours", dist);
  r.Add("hold_lead_s", &p.hold_lead_s, "s", "HOLD-BALL stays where a rolling ball will be this much later", "ours", {0, 10});
  r.Add("hold_max_step_rad", &p.hold_max_step_rad, "rad", "largest angle around the ball per via point when holding", "ours", {0.05, 3.2});
  r.Add("pass_distance_gain", &p.pass_distance_gain, "1", "kick distance asked per metre to the receiver", "ours: the kick model falls short on average", {0.1, 10});
  r.Add("pass_min_distance_m", &p.pass_min_distance_m, "m", "shortest kick asked", "ours", dist);
  r.Add("pass_recover_s", &p.pass_recover_s, "s", "after a kick the passer leaves the ball to the receiver this long", "ours", {0, 60});
  r.Add("getopen_grid", &p.getopen_grid, "1", "GET-OPEN candidate points per axis", "ours (2D keepaway: 5)", {1, 50});
  r.Add("getopen_border_m", &p.getopen_border_m, "m", "GET-OPEN candidates keep this far inside the region", "ours (2D: 15 % border)", dist);
  r.Add("getopen_lane_rad", &p.getopen_lane_rad, "rad", "no taker this close in angle to the pass line", "ours (2D cone 0.3)", {0, 3.2});
  r.Add("getopen_min_pass_m", &p.getopen_min_pass_m, "m", "GET-OPEN candidates nearer the ball are skipped", "ours", dist);
  r.Add("getopen_max_pass_m", &p.getopen_max_pass_m, "m", "GET-OPEN candidates beyond the kick's reach are skipped", "ours (robot kick 5 m)", dist);
  r.Add("getopen_w_taker", &p.getopen_w_taker, "1", "GET-OPEN weight of the distance to the nearest taker", "ours (SPAR repulsion)", {0, 100});
  r.Add("getopen_w_team", &p.getopen_w_team, "1", "GET-OPEN weight of the distance to the nearest other receiver", "ours (SPAR repulsion)", {0, 100});
  r.Add("getopen_w_walk", &p.getopen_w_walk, "1", "GET-OPEN weight of the walking distance", "ours (reachability)", {0, 100});
  r.Add("getopen_period_s", &p.getopen_period_s, "s", "how often the GET-OPEN target is re-chosen", "ours", {0, 10});
  r.Add("getopen_hysteresis_m", &p.getopen_hysteresis_m, "1", "a new GET-OPEN target must beat the current one by this score", "ours", {0, 100});
  r.Add("glance_interval_s", &p.glance_interval_s, "s", "how often the head leaves the ball for a player or a landmark", "ours", {0.05, 1e4});
  r.Add("glance_max_ball_speed_mps", &p.glance_max_ball_speed_mps, "m/s", "no glances while the ball is believed to roll faster", "ours", {0, 100});
  r.Add("glances_per_landmark", &p.glances_per_landmark, "1", "every this many glances one goes to a landmark", "ours", {1, 1000});
  r.Add("glance_reach_rad", &p.glance_reach_rad, "rad", "players farther round than this are not glanced at",
        "ours: the neck yaw clamp 2.0 rad plus 0.1", {0, 3.1416});
  r.Add("fresh_player_s", &p.fresh_player_s, "s", "teammates seen this recently count when judging possession and speed", "ours", pos);
  r.Add("lost_ball_s", &p.lost_ball_s, "s", "a ball neither seen nor heard this long is searched for",
        "ours: the paper's 3 s fallback timeout", pos);
  r.Add("search_turn_rps", &p.search_turn_rps, "rad/s", "turn in place while searching", "ours: half the robot's 1.6 rad/s", {0, 20});
  r.Add("fastest_margin_s", &p.fastest_margin_s, "s", "a teammate is faster to the ball only by this much (ties to the lower index)", "ours", {0, 10});
  r.Add("glance_fresh_ball_s", &p.glance_fresh_ball_s, "s", "glances start only with the ball seen this recently", "ours", pos);
  r.Add("landmark_reach_rad", &p.landmark_reach_rad, "rad", "landmarks farther round than this are not glanced at", "ours", {0, 3.1416});
  r.Add("kick_start_timeout_s", &p.kick_start_timeout_s, "s", "a kick whose motion has not started by then counts as over", "ours", pos);
  r.Add("goto_glance_min_m", &p.goto_glance_min_m, "m", "GOTO-BALL glances only with the ball farther than this", "ours", dist);
  r.Add("taker_glance_min_m", &p.taker_glance_min_m, "m", "the taker glances only with the ball farther than this", "ours", dist);
}

Beliefs TakeBeliefs(const agent::WorldModel& wm) { return {wm.self(), wm.ball(), wm.ball_velocity()}; }

Vec2 PredictBall(const Beliefs& b, const KeeperSkillParams& p, double t_s) {
  // a rolling ball covers v (1 - exp(-k t)) / k
  const double k = p.rolling_decay_per_s;
  const double f = k > 0 ? (1.0 - std::exp(-k * t_s)) / k : t_s;
  return b.ball + b.ball_vel * f;
}

double TimeToReach(const Pose2& pose, Vec2 target, const KeeperSkillParams& p) {
  const Vec2 d = target - pose.p;
  const double dist = std::sqrt(SquaredNorm(d));
  // turning matters only when there is some way to walk
  const double turn = dist > 0.3 ? std::abs(NormalizeAngle(Heading(d) - pose.theta)) : 0.0;
  return dist / p.walk_speed_mps + turn / p.turn_speed_rps;
}

Vec2 InterceptPoint(const Beliefs& b, const KeeperSkillParams& p) {
  // a ball at rest is met where it lies
  if (SquaredNorm(b.ball_vel) < 1e-4) return b.ball;
  // fixed-point iteration: where is the ball when I can be there
  double t = 0;
  Vec2 at = b.ball;
  for (int i = 0; i < 3; ++i) {
    at = PredictBall(b, p, t);
    t = std::min(p.intercept_horizon_s, TimeToReach(b.self, at, p));
  }
  return at;
}

sim::WalkCommand GotoBall(const agent::WorldModel& wm, const agent::SkillParams& sp, const KeeperSkillParams& p,
                          Vec2 intercept) {
  const Vec2 d = intercept - wm.self().p;
  const double dist = std::sqrt(SquaredNorm(d));
  // stop short of the ball, facing it: walking into it would push it away
  const Vec2 target = dist > p.goto_stop_m ? intercept - d * (p.goto_stop_m / dist) : wm.self().p;
  return agent::WalkTo(wm, sp, target, Heading(d));
}

sim::WalkCommand HoldBall(const agent::WorldModel& wm, const agent::SkillParams& sp, const KeeperSkillParams& p,
                          Vec2 ball, std::optional<Vec2> nearest_taker) {
  const Vec2 me = wm.self().p;
  const double my_angle = Heading(me - ball);
  // the side of the ball to stand on: towards the taker, else where I am
  const double want = nearest_taker ? Heading(*nearest_taker - ball) : my_angle;
  const double diff = NormalizeAngle(want - my_angle);
  // on the wrong side: walk around the ball at a distance, a step at a time
  if (std::abs(diff) > p.hold_max_step_rad) {
    const double a = my_angle + (diff > 0 ? 1.0 : -1.0) * p.hold_max_step_rad;
    const Vec2 via = ball + FromPolar(p.hold_circle_m, a);
    return agent::WalkTo(wm, sp, via, Heading(ball - via));
  }
  // between ball and taker, facing the ball
  const Vec2 target = ball + FromPolar(p.hold_distance_m, want);
  return agent::WalkTo(wm, sp, target, NormalizeAngle(want + kPi));
}

PassStep PassBall(const agent::WorldModel& wm, const agent::SkillParams& sp, const KeeperSkillParams& p,
                  Vec2 receiver) {
  PassStep step;
  const agent::KickPlan plan = agent::PlanKick(wm, sp, receiver);
  if (!plan.aligned) {
    step.walk = plan.walk;
    return step;
  }
  // lined up: kick towards the receiver, as far as the believed distance asks
  const Vec2 ball = wm.ball();
  sim::KickCommand k;
  k.foot = sim::Foot::kRight;
  k.direction_rad = NormalizeAngle(Heading(receiver - ball) - wm.self().theta);
  k.distance_m = std::max(p.pass_min_distance_m, p.pass_distance_gain * Distance(ball, receiver));
  step.kick = k;
  return step;
}

// GET-OPEN score of one candidate, or -infinity when it does not qualify.
static double GetOpenScore(const GetOpenInput& in, const KeeperSkillParams& p, Vec2 c) {
  const double lost = -std::numeric_limits<double>::infinity();
  const double dball = Dist(in.ball, c);
  if (dball < p.getopen_min_pass_m || dball > p.getopen_max_pass_m) return lost;
  // the pass lane from the ball must be open: no taker nearer than the candidate within the lane's angle
  const double cos_lane = Cos(p.getopen_lane_rad);
  const Vec2 lane = c - in.ball;
  double near_taker = 4.0;
  for (const Vec2& t : in.takers) {
    const Vec2 to_t = t - in.ball;
    const double dt = std::sqrt(SquaredNorm(to_t));
    if (dt < dball + 0.3 && Dot(lane, to_t) > cos_lane * dball * dt) return lost;
    near_taker = std::min(near_taker, Dist(c, t));
  }
  double near_other = 4.0;
  for (const Vec2& o : in.others) near_other = std::min(near_other, Dist(c, o));
  // repulsion from takers and other receivers, attraction to where I am
  return p.getopen_w_taker * near_taker + p.getopen_w_team * near_other - p.getopen_w_walk * Dist(in.self.p, c);
}

Vec2 GetOpenTarget(const GetOpenInput& in, const KeeperSkillParams& p) {
  const double lx = std::max(0.0, in.half_length_m - p.getopen_border_m);
  const double ly = std::max(0.0, in.half_width_m - p.getopen_border_m);
  const int g = p.getopen_grid;
  double best = -std::numeric_limits<double>::infinity();
  Vec2 best_c{0, 0};
  // the grid, row by row
  for (int i = 0; i < g; ++i) {
    for (int j = 0; j < g; ++j) {
      const double fx = g > 1 ? static_cast<double>(i) / (g - 1) : 0.5;
      const double fy = g > 1 ? static_cast<double>(j) / (g - 1) : 0.5;
      const Vec2 c{-lx + 2 * lx * fx, -ly + 2 * ly * fy};
      const double s = GetOpenScore(in, p, c);
      if (s > best) best = s, best_c = c;
    }
  }
  // keep the current target unless the new one is clearly better
  if (in.current) {
    const double cur = GetOpenScore(in, p, *in.current);
    if (cur > -std::numeric_limits<double>::infinity() && best <= cur + p.getopen_hysteresis_m) return *in.current;
  }
  return std::isfinite(best) ? best_c : Vec2{0, 0};
}

sim::WalkCommand GetOpen(const agent::WorldModel& wm, const agent::SkillParams& sp, Vec2 ball, Vec2 target) {
  return agent::WalkTo(wm, sp, target, Heading(ball - target));
}

}  // namespace ka::keepaway
