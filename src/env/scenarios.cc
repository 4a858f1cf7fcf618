#include "env/scenarios.h"

namespace ka::env {

Status SoccerScenarioParams::Validate() const {
  if (robot_x_min_m > robot_x_max_m || ball_x_min_m > ball_x_max_m)
    return Status::Error("soccer: start area minimum above maximum");
  return Status::Ok();
}

void Describe(SoccerScenarioParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "soccer");
  r.Add("max_time_s", &p.max_time_s, "s", "a run without a goal ends here", "ours: one half (300 s)", {1, 1e5});
  r.Add("robot_x_min_m", &p.robot_x_min_m, "m", "robot start area, x minimum", "ours: own half", {-50, 50});
  r.Add("robot_x_max_m", &p.robot_x_max_m, "m", "robot start area, x maximum", "ours", {-50, 50});
  r.Add("robot_y_abs_m", &p.robot_y_abs_m, "m", "robot start area, |y| maximum", "ours", {0, 50});
  r.Add("ball_x_min_m", &p.ball_x_min_m, "m", "ball start area, x minimum", "ours: around the centre", {-50, 50});
  r.Add("ball_x_max_m", &p.ball_x_max_m, "m", "ball start area, x maximum", "ours", {-50, 50});
  r.Add("ball_y_abs_m", &p.ball_y_abs_m, "m", "ball start area, |y| maximum", "ours", {0, 50});
  r.Add("kick_distance_m", &p.kick_distance_m, "m", "distance asked of each kick", "ours", {0.1, 50});
  r.Add("out_inset_m", &p.out_inset_m, "m", "a ball out of the field is put back this far inside", "ours: simplified kick-in", {0, 5});
}

Status StandingScenarioParams::Validate() const {
  if (min_distance_m > max_distance_m || min_speed_mps > max_speed_mps)
    return Status::Error("standing: minimum above maximum");
  if (!(exclude_after_placement_s >= 0 && exclude_after_placement_s < interval_s))
    return Status::Error("standing.exclude_after_placement_s must be in [0, standing.interval_s)");
  return Status::Ok();
}

void Describe(StandingScenarioParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "standing");
  r.Add("duration_s", &p.duration_s, "s", "length of one run", "simspark-measured.md: 120 s", {1, 1e5});
  r.Add("robot_x_m", &p.robot_x_m, "m", "robot position x", "simspark-measured.md: near (-3, 0)", {-50, 50});
  r.Add("robot_y_m", &p.robot_y_m, "m", "robot position y", "simspark-measured.md", {-50, 50});
  r.Add("interval_s", &p.interval_s, "s", "a new ball every", "simspark-measured.md: 3 s", {0.1, 1e3});
  r.Add("min_distance_m", &p.min_distance_m, "m", "ball placed at least this far from the robot", "simspark-measured.md: 1-5 m", {0.2, 50});
  r.Add("max_distance_m", &p.max_distance_m, "m", "at most this far", "simspark-measured.md", {0.2, 50});
  r.Add("max_bearing_rad", &p.max_bearing_rad, "rad", "ball placed within this bearing of the robot's facing", "ours", {0, 3.1416});
  r.Add("min_speed_mps", &p.min_speed_mps, "m/s", "rolled at least this fast", "simspark-measured.md: 0.5-3 m/s", {0, 20});
  r.Add("max_speed_mps", &p.max_speed_mps, "m/s", "at most this fast", "simspark-measured.md", {0, 20});
  r.Add("exclude_after_placement_s", &p.exclude_after_placement_s, "s",
        "cycles this soon after a ball placement are not scored",
        "ours: the jump's latency (<= 0.04 s) + a monitor period (0.04 s) + a camera period (0.06 s), with room", {0, 10});
}

}  // namespace ka::env
