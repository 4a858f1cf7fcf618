#include "agent/soccer_agent.h"

#include <algorithm>
#include <cmath>

namespace ka::agent {

sim::Command SoccerAgent::Decide(const WorldModel& wm, const sim::Percepts& per) {
  sim::Command cmd;
  // glance at landmarks only while the ball is not about to be kicked
  const bool near_ball = wm.ball_known() && Norm(wm.ball_local()) < 0.6;
  head_.Control(wm, per, !near_ball && state_ != State::kKick, &cmd);
  if (per.fallen) return cmd;

  // a kick motion runs until it ends; then approach again
  if (state_ == State::kKick) {
    if (kick_sent_ && !per.motion_busy) state_ = State::kApproach, kick_sent_ = false;
    else if (!kick_sent_) {
      sim::KickCommand k;
      k.foot = sim::Foot::kRight;
      const Vec2 aim_local = ToLocal(wm.self(), goal_);
      k.direction_rad = Heading(aim_local);
      k.distance_m = std::min(kick_distance_m_, Distance(wm.ball(), goal_) + 1.0);
      cmd.kick = k;
      kick_sent_ = true;
      return cmd;
    } else {
      return cmd;
    }
  }

  // lost: turn in place while the head sweeps
  const bool lost = !wm.ball_known() || wm.time_since_ball_informed() > 3.0;
  if (lost) {
    state_ = State::kSearch;
    cmd.walk.omega_rps = 0.8;
    return cmd;
  }
  state_ = State::kApproach;
  const KickPlan plan = PlanKick(wm, p_, goal_);
  if (plan.aligned && !per.motion_busy) {
    state_ = State::kKick;
    kick_sent_ = false;
    return cmd;  // stop this cycle; the kick is sent next cycle
  }
  cmd.walk = plan.walk;
  return cmd;
}

}  // namespace ka::agent
