// The default soccer behaviour of the paper's Section III experiment: walk
// to the ball, line up, kick towards the opponent goal, repeat; the head
// keeps the ball in view and searches for it when it is lost.
#pragma once

#include "agent/skills.h"
#include "agent/world_model.h"
#include "sim/io/command.h"
#include "sim/io/percept.h"

namespace ka::agent {

class SoccerAgent {
 public:
  SoccerAgent(const SkillParams& skills, Vec2 goal_centre, double kick_distance_m)
      : p_(skills), head_(skills), goal_(goal_centre), kick_distance_m_(kick_distance_m) {}

  // One cycle: the world model has been updated with `percepts`.
  sim::Command Decide(const WorldModel& wm, const sim::Percepts& percepts);

  enum class State { kSearch, kApproach, kKick };
  State state() const { return state_; }

 private:
  SkillParams p_;
  HeadController head_;
  Vec2 goal_;
  double kick_distance_m_;
  State state_ = State::kSearch;
  bool kick_sent_ = false;
};

}  // namespace ka::agent
