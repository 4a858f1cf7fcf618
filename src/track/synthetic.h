// Synthetic ball-and-robot sequences, written once and shared by the tests
// and the benchmarks: a robot walking on an arc with known odometry, a ball
// rolling with the real ball's exponential decay and re-kicked now and
// then, and camera measurements every few cycles with SimSpark-shaped noise
// (range sd proportional to the distance, cross-range sd from the angle
// noise) plus an extra isotropic error standing in for the camera pose.
#pragma once

#include <vector>

#include "core/rng.h"
#include "geometry/geometry.h"
#include "track/tracker.h"

namespace ka::track {

struct SyntheticParams {
  int cycles = 1500;                  // cycles, length of the sequence
  double dt_s = 0.02;                 // s, SimSpark cycle (simspark-measured.md)
  int vision_interval = 3;            // cycles between camera frames (simspark-measured.md)
  double robot_speed_mps = 0.3;       // m/s, forward walk along the arc; ours
  double robot_turn_radps = 0.3;      // rad/s, turn rate of the arc; ours
  Vec2 ball_start_m{1.5, 0.5};        // m, global ball start (the robot starts at the origin facing +x)
  Vec2 ball_vel_mps{0.0, 0.0};        // m/s, global initial ball velocity
  double decay_per_s = 1.0616;        // 1/s, rolling decay (simspark-measured.md)
  double kick_interval_s = 0;         // s, re-kick the ball towards a point near the robot; 0 = never
  double kick_reach_m = 3.0;          // m, kick targets lie within this distance of the robot
  double range_sigma_frac = 0.000965; // 1, range sd / distance (SimSpark vision noise)
  double angle_sigma_rad = 0.1480 * kDegToRad;  // rad, horizontal angle sd (SimSpark vision noise)
  double range_sigma_min_m = 0.0029;  // m, range sd floor: 0.01 rounding (tracking-facts.md §1)
  double extra_sigma_m = 0.0;         // m, isotropic extra error (camera pose); ours
  bool noise = true;                  // false: exact measurements
};

struct SyntheticStep {
  Motion motion;           // exact odometry of this cycle
  bool seen = false;       // a measurement this cycle
  BallMeasurement z;       // the measurement (torso frame), when seen
  Vec2 truth_pos_m;        // true ball in the torso frame after this cycle
  Vec2 truth_vel_mps;      // true ball velocity in torso axes
};

std::vector<SyntheticStep> MakeSynthetic(const SyntheticParams& p, Rng& rng);

}  // namespace ka::track
