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
  double body_radius_m = 0.105;  // m, was 0.10; half the torsos' closest distance when two met: measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double ball_restitution = 0.3;      // 1, normal speed kept by a ball bouncing off a robot's body, ours (soft contact, ERP 0.6)
  // walk limits
  double max_forward_mps = 0.46;  // m/s, was 0.70; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double max_backward_mps = 0.236;  // m/s, was 0.35; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double max_side_mps = 0.198;  // m/s, was 0.35; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double max_turn_rps = 1.5;  // rad/s, was 1.6; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double accel_mps2 = 0.408;  // m/s^2, was 0.8; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): the linear ramp reaching 90 % of full speed when the walk does
  double turn_accel_rps2 = 2.27;  // rad/s^2, was 4.0; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  // motion noise: true motion differs from the walk engine's plan
  double motion_scale_sd = 0.08;      // 1, sd of the per-step speed scale error (foot slip), ours
  double motion_scale_mean = 0.926;  // 1, was 1.0, then 0.948 (calibrate's straight walks); measured in play on rcssserver3d 0.7.2, type 0 (docs/calibration.md, 0.6.3)
  double motion_turn_scale_mean = 0.999;  // 1, was 1.0; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): 1.000
  double motion_drift_sd_mps = 0.019;  // m/s, was 0.02; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double motion_turn_drift_sd_rps = 0.00966;  // rad/s, was 0.03; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double motion_drift_tau_s = 1.0;    // s, correlation time of the drifts, ours: about two steps
  // torso sway while walking (the camera moves with it)
  double step_frequency_hz = 2.16;  // Hz, was 2.0; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): the torso roll's frequency
  double sway_roll_rad = 0.0559;  // rad, was 0.035; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double sway_pitch_rad = 0.0202;  // rad, was 0.020; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double sway_yaw_rad = 0.0328;  // rad, was 0.035; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  // IMU estimate of the torso orientation (gyro integration + accelerometer)
  double imu_error_standing_rad = 0.00202;  // rad, was 0.0005; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double imu_drift_walking_rad = 0.0112;  // rad, was 0.0035; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md), the lean taken out
  double imu_error_tau_s = 2.0;            // s, correlation time of the slow error (gyro drift corrected by gravity), ours
  double imu_error_walking_rad = 0.0259;  // rad, was 0.026; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double imu_error_noise_rad = 0.00697;  // rad, was 0.004; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double imu_lean_forward_rad = 0.0834;  // rad, was 0.0; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double imu_lean_side_rad = 0.0492;  // rad, was 0.0; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  // the share of the estimate's error model (drift, gait, noise) that its yaw carries about the
  // walk's heading, was 1; measured on rcssserver3d 0.7.2, type 0: the landmarks' bearing errors in
  // play (docs/calibration.md, 0.6.3)
  double imu_yaw_error_scale = 0.25;
  // odometry: the walk engine's belief
  double odometry_noise_sd = 0.0;  // 1, was 0.02; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): the live walk's odometry is its plan; the error is all in robot.motion_*
  // neck (SimSpark joint limits, simspark-facts.md 5)
  double neck_yaw_max_rad = 2.0944;   // rad, hj1 range +-120 deg
  double neck_pitch_min_rad = -0.7854;  // rad, hj2 -45 deg
  double neck_pitch_max_rad = 0.7854;   // rad, hj2 +45 deg
  double neck_max_speed_rps = 6.1395;   // rad/s, JointMaxSpeed 351.77 deg/s
  // kick motion
  double kick_duration_s = 3.36;  // s, was 1.0; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double kick_contact_s = 1.34;  // s, was 0.5; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double kick_zone_min_x_m = 0.15;  // m, was 0.09; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): a 2 cm grid of ball places
  double kick_zone_max_x_m = 0.27;  // m, was 0.24; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): a 2 cm grid
  double kick_foot_y_m = 0.045;  // m, was 0.055; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): a 2 cm grid
  double kick_zone_half_width_m = 0.08;  // m, was 0.06; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): a 2 cm grid
  double kick_max_distance_m = 3.16;  // m, was 5.0; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): median of 30 kicks
  double kick_min_distance_m = 3.16;  // m, was 0.0; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): the kick has one strength
  double kick_inward_rad = 0.0712;  // rad, was 0.0; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double kick_distance_sd = 0.0561;  // 1, was 0.15; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double kick_direction_sd_rad = 0.0153;  // rad, was 0.07; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double kick_offcentre_gain = -0.291;  // rad/m, was 4.0; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md)
  double kick_max_angle_rad = 0.0;  // rad, was 0.35; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): the kick goes along the foot
  // 1, was 0.0; measured in play on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: 164 of 1372 kicks (docs/calibration.md)
  double kick_fall_probability = 0.12;
  double kick_fall_after_contact_s = 0.87;  // s, a toppling kick falls this long after the contact; measured: median 2.21 s into the kick, 164 falls
  // a toppling kick leaves the ball where it is (the foot misses it as the body goes over); measured in
  // play on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: 45 of 47 kicks
  // that fell moved the ball under 2 cm, the other two 0.64-0.65 m (docs/calibration.md, 0.6.4); false:
  // it kicks the ball as any other (until 0.6.4)
  bool kick_fall_leaves_ball = true;
  // falls
  double collision_fall_speed_mps = 0.3;  // m/s, relative speed above which a robot collision may topple, ours
  double collision_fall_probability = 0.0;  // 1, was 0.25; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): no flat part, the chance grows with the closing speed
  double collision_fall_per_mps = 0.641;  // 1/(m/s), added to that chance per m/s of closing speed, was 0 (a flat chance); measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): the robots that fell over their closing speeds, 28 robots meeting at 0.45-0.93 m/s
  double push_fall_rate_per_s = 1.0;  // 1/s, while the push goes on, ours at first; measured on rcssserver3d 0.7.2, type 0, in simspark keepaway's always-hold (693 push falls in 673 robot-s of pushing, 1.03 +- 0.08 per s, against 0.97 embedded at this value; docs/calibration.md), so kept
  // 1/s, falls per second of walking at full effort (in proportion to it), was 0.027 (every fall in play
  // counted as a walking fall); measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer
  // --trace: 18 falls while walking in 16437 s of play, the other 164 began in kicks (docs/calibration.md)
  double walk_fall_rate_per_s = 0.0022;
  double fall_shift_sd_m = 0.09;   // m, sd in x and in y of where a fall's get-up leaves the body (carried there over the get-up's rise), was 0 (off); measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace (71 falls, docs/calibration.md, 0.6.7)
  double fall_turn_sd_rad = 0.18;  // rad, sd of the heading a fall's get-up turns the body by, was 0; measured on rcssserver3d 0.7.2, type 0, by simspark getup --trace (40 falls) and the back share (docs/calibration.md)
  double back_fall_shift_m = 0.15;  // m, how far a fall backwards and the back get-up move the body back along its heading (mean), was 0 (off); measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace, three passes (187 back falls, scripts/trace-stats.py getup, docs/calibration.md, 0.6.7)
  double back_fall_share = 0.88;   // 1, share of the falls that go backwards (for robot.back_fall_shift_m and the lying forms), was 0.5; measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer (37 of 42 falls, docs/calibration.md)
  double beam_noise_xy_m = 0.05;      // m, a beam lands uniformly within +-this of the commanded x and y (simspark-measured.md)
  double beam_noise_rad = 0.17453;    // rad, and within +-10 degrees of the commanded heading (simspark-measured.md)
  // where the torso is, besides the walking frame: lying, this far back (a back fall) or ahead of
  // where the robot stood, and a normal sideways; kicking, leant over the support foot. Moves the
  // truth's torso pose and the camera, not the feet; the lying offset turns with the lying torso
  // (robot.lying_turn_sd_rad). 0: off (the torso stays over the feet)
  // Measured in play on rcssserver3d 0.7.2, type 0 (simspark track --scenario soccer --trace,
  // seeds 1-10): the monitor's torso against where it last stood upright (tilted under 10 deg),
  // along and across the lying torso's up axis (docs/calibration.md, 0.6.5); 0.33 m (both sides)
  // and 0.24 m, measured against the belief and not turned with the torso, until 0.6.5
  double lying_torso_offset_m = 0.40;        // m, on its back: 148 falls, 12640 cycles, 0.404, sd 0.076
  double lying_torso_offset_front_m = 0.17;  // m, on its front: 29 falls, 5643 cycles, 0.173, sd 0.208
  double lying_torso_side_sd_m = 0.059;      // m, across, on its back: the same 12640 cycles
  double kick_torso_shift_m = 0.043;    // m, at the kick's middle, measured (246 kicks); 0 until 0.6.3
  // a toppling kick: when the fall begins the torso has gone this far over the support foot (mean)
  // and this much further (sd, along and across the heading); the lying torso's offset starts
  // from there. Measured in play on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer
  // --trace, seeds 1-10 twice (0.6.6 agent): 165 falls, every one in a kick, the monitor's torso at
  // the last cycle under 10 deg of tilt against the belief, in its heading: across median +0.078 m,
  // robust sd 0.073, along as walking (median -0.041 against -0.038) with robust sd 0.051; the sds
  // less walking's (0.016 across, 0.021 along) in quadrature (docs/calibration.md, 0.6.6); 0 until 0.6.6
  double topple_torso_shift_m = 0.078;     // m
  double topple_torso_along_sd_m = 0.046;  // m
  double topple_torso_across_sd_m = 0.071; // m
  // the get-up stands the body where the toppling kick's torso began to fall (the place above,
  // besides robot.back_fall_shift_m and robot.fall_shift_sd_m). Measured in play on rcssserver3d
  // 0.7.2, type 0, by simspark track --scenario soccer --trace, seeds 1-10 (0.6.7 agent): 71 falls,
  // the monitor's torso on the first walking cycle after the get-up against its place at the last
  // cycle under 10 deg of tilt, across its heading: median +0.016 m (sd 0.090), where against the
  // stand before the kick +0.082 (docs/calibration.md, 0.6.7); off until 0.6.7
  bool getup_at_topple = true;
  // the camera goes on working while the robot is down, from a lying torso: pitched this far (back
  // falls negative) with its centre this high, then back upright during the get-up's last 40 %, as
  // the lying offset. The IMU estimate reports the lying attitude. Measured in play on rcssserver3d
  // 0.7.2, type 0, by simspark track --scenario soccer --trace: the torso's tilt from the monitor's
  // up axis and its height over the first 70 % of the down time (docs/calibration.md, 0.6.4); false:
  // blind while down (until 0.6.4)
  bool lying_vision = true;
  // a back fall's torso follows the real back get-up's phases rather than lying still until the rise:
  // its pitch, height and place along the heading by time (the sit-up, the throw down, the snap
  // onto its feet, the squat and the rise; BackGetUpPhase). Measured on rcssserver3d 0.7.2, type 0,
  // by simspark track --scenario soccer --trace, seeds 1-10 three times (0.6.7 agent): 169 back falls
  // without a retry, the monitor's torso by 0.125 s from the fallen flag, medians (scripts/trace-stats.py
  // getup; docs/calibration.md, 0.6.7); off: lying at robot.lying_pitch_back_rad until the rise (until 0.6.7)
  bool back_getup_phases = true;
  double lying_pitch_back_rad = -1.31;  // rad, -74.9 deg: 42 back falls, 5016 cycles down
  double lying_pitch_front_rad = 1.78;  // rad, 101.8 deg: 8 front falls, 2408 cycles (past flat: the front get-up's pike)
  double lying_height_back_m = 0.090;   // m, the torso centre above the ground, the same back falls
  double lying_height_front_m = 0.134;  // m, the same front falls
  // rad, sd of the turn of the lying torso from the walking frame's heading, drawn at the fall (the
  // body twists as it falls), undone by the rise; unknown to odometry and, but with
  // robot.imu_sees_unreported_turn, to the IMU estimate (the
  // get-up's own lasting turn is robot.fall_turn_sd_rad). Measured the same way: the heading of the
  // monitor's torso axis against the belief's over the first 60 % of 42 back falls' down time, rms
  // 33.7 deg (mean -13.9; docs/calibration.md, 0.6.4); 0: off
  double lying_turn_sd_rad = 0.59;
  // the IMU estimate's yaw carries the turn odometry has not reported yet: a kick's (skill_turn)
  // and the lying torso's (robot.lying_turn_sd_rad), as the live agent's torso orientation does
  // with the gyro (simspark.unreported_turn); off: neither is seen
  bool imu_sees_unreported_turn = true;  // as the live agent's (simspark.unreported_turn); was off until 0.6.5
  // a kick turns the body between the ball's contact and the kick's end, by a turn drawn at the
  // contact: usually a few hundredths of a radian, now and then half a radian (a stumble). The walk's
  // odometry reports it when the walk resumes (the live engine's motion.skill_turn_odometry)
  // (0: off). Measured in play on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer
  // --trace, the 1007 kicks that ended upright, walking on (scripts/trace-stats.py skills;
  // docs/calibration.md); was 0 (no turn)
  double kick_turn_sd_rad = 0.027;          // rad, rms of the 970 turns of at most 0.1 rad
  double kick_big_turn_probability = 0.037; // 1, 37 of the 1007 turned more
  double kick_big_turn_sd_rad = 0.51;       // rad, their rms (most of them to the right)
  double getup_time_s = 3.35;  // s, was 3.5; measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): front and back falls
  // s, the get-up's last part: up enough that the fall detection has cleared (the percept's fallen off),
  // the motion still running (motion_busy on); measured in play on rcssserver3d 0.7.2, type 0, by
  // simspark track --scenario soccer --trace: the motion busy for 0.80 s (sd 0.24) after the fall's flag cleared, 49 falls
  // (docs/calibration.md, 0.6.4); was 0 (fallen until the get-up's end) until 0.6.4
  double getup_busy_tail_s = 0.80;
  // a first get-up that fails (the back get-up stands within 4 s in 80 % of falls, docs/motion.md): the
  // robot stays down this much longer. Measured in play on rcssserver3d 0.7.2, type 0, by simspark
  // track --scenario soccer --trace: 8 of 50 falls lay face down with the head behind where they stood
  // (back falls rolled over), down 6.02 s against 2.39 s (docs/calibration.md, 0.6.4); 0 until 0.6.4
  double getup_retry_probability = 0.16;  // 1
  double getup_retry_s = 3.63;            // s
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
  double kick_turn = 0;            // the turn the running kick makes after contact (drawn at contact)
  double kick_fall_at_s = -1;      // the running kick topples the kicker at this kick_timer (drawn at contact; < 0: it does not)
  double skill_turn = 0;           // turned while a motion ran, for the odometry once the walk resumes
  double fallen_timer = -1;        // >= 0 while lying / getting up
  Vec2 getup_shift;                // where the get-up will leave the body, field frame (drawn at the fall; carried there over the rise)
  double getup_turn = 0;           // and how far it turns it
  Vec2 lying_offset;               // where the torso lies from the walking frame, body frame (drawn at the fall)
  bool fell_back = false;          // the fall went backwards (drawn at the fall, with the forms that need it)
  double lying_turn = 0;           // the lying torso's turn from the walking frame (drawn at the fall)
  double getup_extra_s = 0;        // this fall's get-up takes this much longer (a failed first attempt; drawn at the fall)
  // what the walk engine believes it moved over the last step
  Odometry odometry;
};

bool MotionBusy(const RobotState& s);
// What the percept calls fallen: down, before the get-up's busy tail (robot.getup_busy_tail_s).
bool ShowsFallen(const RobotState& s, const RobotParams& p);
// The torso's pose: the walking frame's, moved while lying (robot.lying_torso_*) and while kicking
// (robot.kick_torso_shift_m). The camera and the truth's robot pose follow it; the feet do not.
Pose2 TorsoPose(const RobotState& s, const RobotParams& p);
// rad, the lying torso's turn from the walking frame's heading now (robot.lying_turn_sd_rad): the
// turn drawn at the fall while down, undone by the rise; 0 otherwise.
double LyingTurn(const RobotState& s, const RobotParams& p);
// How long this fall keeps the robot down: robot.getup_time_s, longer when its first get-up failed.
double DownTime(const RobotState& s, const RobotParams& p);
// Down (fallen_timer >= 0): how far the get-up has brought the torso back over the feet, 0 lying to
// 1 up, over the last 40 % of robot.getup_time_s before the down time's end; 0 when not down.
double GetUpRise(const RobotState& s, const RobotParams& p);
// Where a back fall's torso is in the real back get-up's phases (robot.back_getup_phases): its
// pitch (back negative), its centre's height, the share of the way from there to standing height
// that the last of the rise has gone, and how far it lies from the body against lying still (1: as
// robot.lying_torso_offset_m, 0: over the feet). `valid` false: not such a fall.
struct BackGetUpPhase {
  bool valid = false;
  double pitch_rad = 0, height_m = 0, to_standing = 0, off_feet = 0;
};
BackGetUpPhase BackGetUpAt(const RobotState& s, const RobotParams& p);
// The lying torso's height above the ground while down with robot.lying_vision (the rise brings it
// to `standing_m`); `standing_m` otherwise.
double TorsoHeight(const RobotState& s, const RobotParams& p, double standing_m);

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
// How hard the robot walks, 0..1: the largest of its forward, sideways and
// turning speeds over their limits. Drives sway, the IMU's error and walking falls.
double WalkEffort(const RobotState& s, const RobotParams& p);

}  // namespace ka::sim
