// A Nao-sized robot body for the embedded simulator: an omnidirectional
// walk with speed and acceleration limits and motion noise, the walk
// engine's odometry, torso sway and the IMU's estimate of it, a neck with
// SimSpark's limits, a kick motion and falls. Planar rigid-body state; the
// 22 joints are not simulated (see docs/simulator.md for why that suffices
// for ball tracking and keepaway).
#pragma once

#include "core/params.h"
#include "core/rng.h"
#include "geometry/geometry.h"
#include "sim/io/command.h"
#include "sim/io/percept.h"

namespace ka::sim {

struct RobotParams {
  // body
  double body_radius_m = 0.10;        // m, collision radius; Nao torso box 0.1 x 0.1 plus arms (simspark-facts.md 5)
  double ball_restitution = 0.3;      // 1, normal speed kept by a ball bouncing off a robot's body, ours (soft contact, ERP 0.6)
  // walk limits
  double max_forward_mps = 0.70;      // m/s, UT Austin Villa 2011 sprint walk 0.64-0.71 (simspark-facts.md 5)
  double max_backward_mps = 0.35;     // m/s, ours: about half the forward speed, as in 2011 omnidirectional walks
  double max_side_mps = 0.35;         // m/s, ours: same reasoning
  double max_turn_rps = 1.6;          // rad/s, ours: ~90 deg/s turn in place
  double accel_mps2 = 0.8;            // m/s^2, ours: 0 to full speed in ~0.9 s
  double turn_accel_rps2 = 4.0;       // rad/s^2, ours
  // motion noise: true motion differs from the walk engine's plan
  double motion_scale_sd = 0.08;      // 1, sd of the per-step speed scale error (foot slip), ours
  double motion_scale_mean = 1.0;     // 1, the true distance walked over the planned (odometry's) on average, ours (1: none)
  double motion_turn_scale_mean = 1.0;  // 1, the same for the turn, ours (1: none)
  double motion_drift_sd_mps = 0.02;  // m/s, sd of a slowly varying lateral/forward drift, ours
  double motion_turn_drift_sd_rps = 0.03;  // rad/s, sd of a slowly varying turn drift, ours (~2 deg/s)
  double motion_drift_tau_s = 1.0;    // s, correlation time of the drifts, ours: about two steps
  // torso sway while walking (the camera moves with it)
  double step_frequency_hz = 2.0;     // Hz, ours: gait cycle of a 2011 Nao walk (~0.25 s per step)
  double sway_roll_rad = 0.035;       // rad, ~2 deg lateral roll amplitude at full speed, ours
  double sway_pitch_rad = 0.020;      // rad, ~1.1 deg pitch oscillation amplitude at full speed, ours
  double sway_yaw_rad = 0.035;        // rad, ~2 deg yaw oscillation at full speed, ours
  // IMU estimate of the torso orientation (gyro integration + accelerometer)
  double imu_error_standing_rad = 0.0005;  // rad, ~0.03 deg sd of the slow error standing: SimSpark's GYR and ACC are noise-free, so a still torso's tilt is known well, ours; changed from 0.0035 after looking at the standing errors (60 % high then), not measured
  double imu_drift_walking_rad = 0.0035;   // rad, ~0.2 deg sd of the slow error added at full walk speed, ours
  double imu_error_tau_s = 2.0;            // s, correlation time of the slow error (gyro drift corrected by gravity), ours
  double imu_error_walking_rad = 0.026;    // rad, ~1.5 deg amplitude at full walk speed of the error that follows the gait: the accelerometer's gravity reference is corrupted by the step accelerations, ours
  double imu_error_noise_rad = 0.004;      // rad, ~0.2 deg sd of a fast (0.1 s) error while walking at full speed, ours
  double imu_lean_forward_rad = 0.0;       // rad, the estimate's pitch error walking forward at full speed (backward: the other way), ours (0: none)
  double imu_lean_side_rad = 0.0;          // rad, its roll error walking sideways at full speed, ours (0: none)
  // odometry: the walk engine's belief
  double odometry_noise_sd = 0.02;    // 1, relative sd of the reported increment, ours
  // neck (SimSpark joint limits, simspark-facts.md 5)
  double neck_yaw_max_rad = 2.0944;   // rad, hj1 range +-120 deg
  double neck_pitch_min_rad = -0.7854;  // rad, hj2 -45 deg
  double neck_pitch_max_rad = 0.7854;   // rad, hj2 +45 deg
  double neck_max_speed_rps = 6.1395;   // rad/s, JointMaxSpeed 351.77 deg/s
  // kick motion
  double kick_duration_s = 1.0;       // s, ours: a 2011 stabilised kick takes about a second
  double kick_contact_s = 0.5;        // s, time from start to the foot meeting the ball, ours
  double kick_zone_min_x_m = 0.09;    // m, nearest ball centre ahead of the torso the foot reaches, ours (foot 0.16 m long)
  double kick_zone_max_x_m = 0.24;    // m, farthest, ours
  double kick_foot_y_m = 0.055;       // m, lateral offset of each foot (Nao hip offset 0.055, simspark-facts.md 5)
  double kick_zone_half_width_m = 0.06;  // m, lateral tolerance around the foot, ours
  double kick_max_distance_m = 5.0;   // m, ours: weak 2011 kicks (the paper: "pass speed and distance are relatively weak")
  double kick_min_distance_m = 0.0;   // m, the softest kick: a kick of one strength has min = max; ours (0: any)
  double kick_inward_rad = 0.0;       // rad, the kick's mean direction off its aim towards the support foot's side, ours (0: none)
  double kick_distance_sd = 0.15;     // 1, relative sd of the distance, ours
  double kick_direction_sd_rad = 0.07;  // rad, ~4 deg sd of the direction, ours
  double kick_offcentre_gain = 4.0;   // rad/m, direction error per metre of lateral miss of the sweet spot, ours
  double kick_max_angle_rad = 0.35;   // rad, largest kick direction off the body axis, ours
  double kick_fall_probability = 0.03;   // 1, chance that a kick makes the robot fall, ours
  // falls
  double collision_fall_speed_mps = 0.3;  // m/s, relative speed above which a robot collision may topple, ours
  double collision_fall_probability = 0.25;  // 1, chance that each robot topples when such a contact starts, ours
  double push_fall_rate_per_s = 1.0;  // 1/s, while the push goes on: 2011 Nao walks did not withstand being pushed for long; ours, about one fall per second of pushing; not measured, and always-hold runs 16 / 31 / 92 s at 0.3 / 1 / 3 per second (docs/keepaway.md)
  double beam_noise_xy_m = 0.05;      // m, a beam lands uniformly within +-this of the commanded x and y (simspark-measured.md)
  double beam_noise_rad = 0.17453;    // rad, and within +-10 degrees of the commanded heading (simspark-measured.md)
  double getup_time_s = 3.5;          // s, lying plus get-up motion, ours (2011 get-ups took several seconds)
  // contact
  double contact_friction = 1.0;      // 1, share of two touching robots' sliding past each other that the contact stops (1: they stick), SimSpark contacts have mu = dInfinity (simspark-facts.md); added after looking at always-hold episodes (docs/keepaway.md)

  Status Validate() const;
};
void Describe(RobotParams& p, ParamRegistry& r);

// Ground-truth state of one robot (simulator side only).
struct RobotState {
  Pose2 pose;                      // true pose of the walking frame in the field
  Vec2 vel_body;                   // current (planned) velocity in the body frame
  double omega = 0;                // planned turn rate
  double neck_yaw = 0, neck_pitch = 0;
  double neck_yaw_speed = 0, neck_pitch_speed = 0;  // commanded joint speeds (persist, as in SimSpark)
  double gait_phase = 0;
  TorsoOrientation sway;           // true torso orientation relative to the walking frame
  TorsoOrientation imu_error;      // the IMU estimate's error
  TorsoOrientation imu_drift;      // its slow part
  Vec2 drift;                      // slowly varying body-frame velocity error
  double turn_drift = 0;
  // motions
  double kick_timer = -1;          // >= 0 while a kick runs
  bool kick_contact_done = false;
  KickCommand kick;
  double fallen_timer = -1;        // >= 0 while lying / getting up
  // what the walk engine believes it moved over the last step
  Odometry odometry;
};

bool MotionBusy(const RobotState& s);

// What a step derives from the parameters and the cycle length alone: the
// decay a = exp(-dt / tau) and innovation scale sqrt(1 - a^2) of the
// Ornstein-Uhlenbeck walk drifts and slow IMU error. The simulator makes it
// once; nothing else depends on it.
struct RobotStepFactors {
  struct Ou {
    double a = 1, k = 0;
  };
  double dt_s = 0;
  Ou drift, imu;
};
RobotStepFactors MakeRobotStepFactors(const RobotParams& p, double dt_s);

// Applies one cycle of the robot's own dynamics for the command being
// executed: walk limits, motion noise, sway, IMU error, neck.
void StepRobot(RobotState& s, const RobotParams& p, const Command& cmd, const RobotStepFactors& f, Rng& rng);
// The same with the factors made for this call.
void StepRobot(RobotState& s, const RobotParams& p, const Command& cmd, double dt_s, Rng& rng);

}  // namespace ka::sim
