// The scenarios of `track` (env/soccer_env.h plays them): the paper's default
// soccer behaviour until a goal, and the standing robot the real server was
// measured with.
#pragma once

#include "core/params.h"

namespace ka::env {

struct SoccerScenarioParams {
  double max_time_s = 300.0;          // s, a run without a goal ends here, ours (a half is 300 s, simspark-facts.md 6)
  double robot_x_min_m = -7.0;        // m, start area of the robot, ours: own half
  double robot_x_max_m = -3.0;        // m
  double robot_y_abs_m = 4.0;         // m
  double ball_x_min_m = -2.0;         // m, start area of the ball, ours: around the centre
  double ball_x_max_m = 2.0;          // m
  double ball_y_abs_m = 3.0;          // m
  double kick_distance_m = 5.0;       // m, distance the agent asks its kicks for, ours (robot.kick_max_distance_m caps it)
  double out_inset_m = 0.3;           // m, a ball out of the field is put back this far inside (a simplified kick-in), ours
  Status Validate() const;
};
void Describe(SoccerScenarioParams& p, ParamRegistry& r);

struct StandingScenarioParams {
  double duration_s = 120.0;          // s, one run (simspark-measured.md: 120 s, 40 balls)
  double robot_x_m = -3.0;            // m, robot beamed near (-3, 0) (simspark-measured.md)
  double robot_y_m = 0.0;             // m
  double interval_s = 3.0;            // s, a new ball every 3 s (simspark-measured.md)
  double min_distance_m = 1.0;        // m, ball put 1-5 m away (simspark-measured.md)
  double max_distance_m = 5.0;        // m
  double max_bearing_rad = 1.0472;    // rad, placed within +-60 deg of the robot's facing, ours (the measurement does not say; 92 % of its cycles had the ball in view)
  double min_speed_mps = 0.5;         // m/s, rolled at 0.5-3 m/s (simspark-measured.md)
  double max_speed_mps = 3.0;         // m/s
  // s, cycles this soon after a placement are not scored. Ours: the ball
  // jumps at the server's next cycle or two after the trainer's command
  // (<= 0.04 s), the 25 Hz monitor shows it within 0.04 s (its truth is
  // interpolated across the jump until then), and the next camera frame
  // comes within 0.06 s; 0.2 s covers the three with room. A teleport is
  // not a thing a tracker meets in a game.
  double exclude_after_placement_s = 0.2;
  Status Validate() const;
};
void Describe(StandingScenarioParams& p, ParamRegistry& r);

}  // namespace ka::env
