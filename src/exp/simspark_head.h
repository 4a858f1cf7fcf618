// Parameters of the live SimSpark agent's head control, apart so that
// exp::Config can hold them.
#pragma once

#include "core/params.h"
#include "core/status.h"

namespace ka::exp {

// Neck control of the live agent: P control of the neck yaw (and pitch)
// towards the ball's direction at the last camera frame, a sweep when the
// ball is lost (the measured setup, simspark-measured.md "Ball tracking on
// the real server").
struct HeadControlParams {
  double yaw_gain_per_s = 4.0;        // 1/s, neck yaw speed per radian of yaw error; ours: settles in ~3 frames without overshoot at 60 ms vision
  double pitch_gain_per_s = 3.0;      // 1/s, neck pitch speed per radian of pitch error; ours
  double max_speed_rps = 3.0;         // rad/s, commanded neck speed limit; ours, half of SimSpark's 6.1395 clamp (simspark-facts.md §5)
  double target_vertical_deg = -25.0; // deg, where the ball is held vertically in the image; ours: keeps the ground near the robot in view
  double lost_after_s = 0.5;          // s, ball unseen this long starts the search sweep; ours: ~8 camera frames
  double sweep_yaw_deg = 110.0;       // deg, sweep amplitude (the joint allows 120, simspark-facts.md §5)
  double sweep_speed_rps = 1.5;       // rad/s, sweep speed; ours: one sweep in ~2.5 s, sharp images at 60 ms frames
  double sweep_pitch_deg = -30.0;     // deg, neck pitch while sweeping; ours: looks at 1-5 m
  Status Validate() const;
};
void Describe(HeadControlParams& p, ParamRegistry& r);  // keys "head.<field>"

}  // namespace ka::exp
