#include "sim/robot.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace ka::sim {

Status RobotParams::Validate() const {
  if (kick_contact_s >= kick_duration_s) return Status::Error("robot.kick_contact_s must be below robot.kick_duration_s");
  if (getup_busy_tail_s >= getup_time_s && getup_time_s > 0) return Status::Error("robot.getup_busy_tail_s must be below robot.getup_time_s");
  if (kick_contact_s + kick_fall_after_contact_s >= kick_duration_s)
    return Status::Error("robot.kick_contact_s plus robot.kick_fall_after_contact_s must be below robot.kick_duration_s");
  if (kick_min_distance_m > kick_max_distance_m) return Status::Error("robot.kick_min_distance_m must not exceed robot.kick_max_distance_m");
  if (kick_zone_min_x_m >= kick_zone_max_x_m) return Status::Error("robot.kick_zone_min_x_m must be below robot.kick_zone_max_x_m");
  if (neck_pitch_min_rad >= neck_pitch_max_rad) return Status::Error("robot.neck_pitch_min_rad must be below robot.neck_pitch_max_rad");
  return Status::Ok();
}

void Describe(RobotParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "robot");
  const Range pos{0, 1e3}, unit{0, 1};
  r.Add("body_radius_m", &p.body_radius_m, "m", "collision radius of a robot", "half the torsos' closest distance when two met: measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.10", {0.01, 1});
  r.Add("ball_restitution", &p.ball_restitution, "1", "normal speed kept by a ball bouncing off a robot", "ours: soft contact", unit);
  r.Add("max_forward_mps", &p.max_forward_mps, "m/s", "forward walk speed limit", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.70", {0.01, 5});
  r.Add("max_backward_mps", &p.max_backward_mps, "m/s", "backward walk speed limit", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.35", {0.01, 5});
  r.Add("max_side_mps", &p.max_side_mps, "m/s", "sideways walk speed limit", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.35", {0.01, 5});
  r.Add("max_turn_rps", &p.max_turn_rps, "rad/s", "turn rate limit", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 1.6", {0.01, 20});
  r.Add("accel_mps2", &p.accel_mps2, "m/s^2", "walk acceleration limit", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): the linear ramp reaching 90 % of full speed when the walk does; was 0.8", {0.01, 50});
  r.Add("turn_accel_rps2", &p.turn_accel_rps2, "rad/s^2", "turn acceleration limit", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 4.0", {0.01, 100});
  r.Add("motion_scale_sd", &p.motion_scale_sd, "1", "sd of the per-step speed scale error (slip)", "ours", unit);
  r.Add("motion_scale_mean", &p.motion_scale_mean, "1", "true distance walked over the planned one (the odometry's), on average", "measured on rcssserver3d 0.7.2, type 0, in play by simspark track --scenario soccer --trace: 0.923 true over planned over 4878 windows of 1 s walking forward (scripts/trace-stats.py odometry), which 0.926 gives in the embedded play (0.927; docs/calibration.md, 0.6.3); was 1.0, then 0.948 from simspark calibrate's straight walks", {0.1, 3});
  r.Add("motion_turn_scale_mean", &p.motion_turn_scale_mean, "1", "true turn over the planned one, on average", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): 1.000; was 1.0", {0.1, 3});
  r.Add("motion_drift_sd_mps", &p.motion_drift_sd_mps, "m/s", "sd of slowly varying walk drift", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.02", pos);
  r.Add("motion_turn_drift_sd_rps", &p.motion_turn_drift_sd_rps, "rad/s", "sd of slowly varying turn drift", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.03", pos);
  r.Add("motion_drift_tau_s", &p.motion_drift_tau_s, "s", "correlation time of the drifts", "ours: about two steps", {0.01, 100});
  r.Add("step_frequency_hz", &p.step_frequency_hz, "Hz", "gait cycle frequency", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): the torso roll's frequency; was 2.0", {0.1, 10});
  r.Add("sway_roll_rad", &p.sway_roll_rad, "rad", "torso roll amplitude at full walk speed", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.035", {0, 0.5});
  r.Add("sway_pitch_rad", &p.sway_pitch_rad, "rad", "torso pitch amplitude at full walk speed", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.020", {0, 0.5});
  r.Add("sway_yaw_rad", &p.sway_yaw_rad, "rad", "torso yaw amplitude at full walk speed", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.035", {0, 0.5});
  r.Add("imu_error_standing_rad", &p.imu_error_standing_rad, "rad", "sd of the slow torso-orientation estimate error standing", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.0005", {0, 0.5});
  r.Add("imu_drift_walking_rad", &p.imu_drift_walking_rad, "rad", "sd of the slow IMU error added at full walk speed", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md), the lean taken out; was 0.0035", {0, 0.5});
  r.Add("imu_error_tau_s", &p.imu_error_tau_s, "s", "correlation time of the slow IMU error", "ours", {0.01, 100});
  r.Add("imu_error_walking_rad", &p.imu_error_walking_rad, "rad", "amplitude at full walk speed of the IMU error that follows the gait", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.026", {0, 0.5});
  r.Add("imu_error_noise_rad", &p.imu_error_noise_rad, "rad", "sd at full walk speed of a fast IMU error", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.004", {0, 0.5});
  r.Add("imu_lean_forward_rad", &p.imu_lean_forward_rad, "rad", "IMU estimate's pitch error (leaning back) walking forward at full speed, in proportion to the speed", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.0", {-0.5, 0.5});
  r.Add("imu_yaw_error_scale", &p.imu_yaw_error_scale, "1",
        "the share of the IMU estimate's error (drift, gait, noise) that its torso yaw about the walk's heading carries, against its roll and pitch",
        "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer: the landmarks' bearing errors in play, 0.038-0.042 / 0.057-0.065 / 0.094-0.107 m at 5-10 / 10-15 / 15+ m, which 0.25 gives (docs/calibration.md); was 1", {0, 10});
  r.Add("imu_lean_side_rad", &p.imu_lean_side_rad, "rad", "IMU estimate's roll error (leaning away) walking sideways at full speed, in proportion", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.0", {-0.5, 0.5});
  r.Add("odometry_noise_sd", &p.odometry_noise_sd, "1", "relative sd of the reported odometry increment", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): the live walk's odometry is its plan; the error is all in robot.motion_*; was 0.02", unit);
  r.Add("neck_yaw_max_rad", &p.neck_yaw_max_rad, "rad", "neck yaw limit (hj1 +-120 deg)", "SimSpark naoneckhead.rsg (simspark-facts.md 5)", {0, 3.2});
  r.Add("neck_pitch_min_rad", &p.neck_pitch_min_rad, "rad", "neck pitch lower limit (hj2 -45 deg)", "SimSpark (simspark-facts.md 5)", {-1.6, 1.6});
  r.Add("neck_pitch_max_rad", &p.neck_pitch_max_rad, "rad", "neck pitch upper limit (hj2 +45 deg)", "SimSpark (simspark-facts.md 5)", {-1.6, 1.6});
  r.Add("neck_max_speed_rps", &p.neck_max_speed_rps, "rad/s", "joint speed limit (351.77 deg/s)", "SimSpark hingejoint.rsg (simspark-facts.md 5)", {0.01, 50});
  r.Add("kick_duration_s", &p.kick_duration_s, "s", "length of the kick motion", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 1.0", {0.05, 10});
  r.Add("kick_contact_s", &p.kick_contact_s, "s", "time from kick start to foot contact", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.5", {0.01, 10});
  r.Add("kick_zone_min_x_m", &p.kick_zone_min_x_m, "m", "nearest ball distance ahead of the torso the foot reaches", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): a 2 cm grid of ball places; was 0.09", {0, 1});
  r.Add("kick_zone_max_x_m", &p.kick_zone_max_x_m, "m", "farthest ball distance the foot reaches", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): a 2 cm grid; was 0.24", {0, 1});
  r.Add("kick_foot_y_m", &p.kick_foot_y_m, "m", "lateral offset of a foot", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): a 2 cm grid; was 0.055", {0, 0.5});
  r.Add("kick_zone_half_width_m", &p.kick_zone_half_width_m, "m", "lateral tolerance around the foot", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): a 2 cm grid; was 0.06", {0.001, 0.5});
  r.Add("kick_max_distance_m", &p.kick_max_distance_m, "m", "longest rolling distance of a kick", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): median of 50 kicks; was 5.0", {0.1, 50});
  r.Add("kick_min_distance_m", &p.kick_min_distance_m, "m", "shortest rolling distance of a kick (= the longest: a kick of one strength)", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): the kick has one strength; was 0.0", {0, 50});
  r.Add("kick_inward_rad", &p.kick_inward_rad, "rad", "mean kick direction off its aim, towards the support foot's side", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.0", {-1, 1});
  r.Add("kick_distance_sd", &p.kick_distance_sd, "1", "relative sd of the kick distance", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.15", unit);
  r.Add("kick_direction_sd_rad", &p.kick_direction_sd_rad, "rad", "sd of the kick direction", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 0.07", {0, 1});
  r.Add("kick_offcentre_gain", &p.kick_offcentre_gain, "rad/m", "direction error per metre the foot misses the ball's centre", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md); was 4.0", {-100, 100});
  r.Add("kick_max_angle_rad", &p.kick_max_angle_rad, "rad", "largest kick direction off the body axis", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): the kick goes along the foot; was 0.35", {0, 1.6});
  r.Add("kick_fall_probability", &p.kick_fall_probability, "1", "chance a kick topples the kicker",
        "measured in play on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: 164 of 1372 kicks (docs/calibration.md; "
        "simspark calibrate's kicks from a settled stand: 0 of 131); was 0.0", unit);
  r.Add("kick_fall_after_contact_s", &p.kick_fall_after_contact_s, "s", "a toppling kick falls this long after the ball's contact",
        "measured in play on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: median 2.21 s into the kick, 164 falls (docs/calibration.md)", {0, 10});
  r.Add("kick_fall_leaves_ball", &p.kick_fall_leaves_ball, "a toppling kick (robot.kick_fall_probability) leaves the ball where it is",
        "measured in play on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: 45 of 47 kicks that fell moved the ball under 2 cm, "
        "the other two 0.64-0.65 m (docs/calibration.md, 0.6.4); was off (the toppling kick kicked the ball) until 0.6.4");
  r.Add("collision_fall_speed_mps", &p.collision_fall_speed_mps, "m/s", "relative speed above which robots may topple on contact", "ours", pos);
  r.Add("collision_fall_probability", &p.collision_fall_probability, "1", "chance each robot topples when such a contact starts", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): no flat part, see robot.collision_fall_per_mps; was 0.25", unit);
  r.Add("collision_fall_per_mps", &p.collision_fall_per_mps, "1/(m/s)", "added to robot.collision_fall_probability per m/s of closing speed (the chance at most 1)", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): the robots that fell over their closing speeds, 28 robots meeting at 0.45-0.93 m/s; was 0 (a flat chance)", {0, 100});
  r.Add("push_fall_rate_per_s", &p.push_fall_rate_per_s, "1/s", "fall rate of each robot while a push goes on",
        "ours at first, then measured on rcssserver3d 0.7.2, type 0, in simspark keepaway's always-hold: 693 push falls in 673 robot-s of pushing (1.03 +- 0.08 per s) against 0.97 per s embedded at this value, by the same contact meter (docs/calibration.md), so kept; always-hold runs 16 / 31 / 92 s at 0.3 / 1 / 3 (docs/keepaway.md)", {0, 1000});
  r.Add("walk_fall_rate_per_s", &p.walk_fall_rate_per_s, "1/s",
        "falls per second of walking at full effort (forward, sideways or turning speed over its limit), in proportion to the effort",
        "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: 18 falls began while walking in 16437 s of play, "
        "0.0011 per s, which the embedded soccer runs show at this rate (0.0152 per s at 0.03; docs/calibration.md); the other 164 began in kicks "
        "(robot.kick_fall_probability); was 0.027, every fall in play counted as a walking fall", {0, 100});
  const char* getup_src = "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace, seeds 1-10 (0.6.7 agent): the monitor's torso on the first walking cycle after a get-up against its place at the last cycle under 10 deg of tilt, along and across its heading (docs/calibration.md, 0.6.7)";
  r.Add("fall_shift_sd_m", &p.fall_shift_sd_m, "m", "sd in x and in y of the shift a fall's get-up gives the body, carried over the get-up's rise (its last 40 %), unknown to odometry",
        std::string(getup_src) + ": 71 falls (the first pass), sd 0.087 m along (back falls), 0.090 across; was 0 (off) until 0.6.7, when the body moved at the get-up's end and made contacts with an impact the real robots do not show", {0, 10});
  r.Add("fall_turn_sd_rad", &p.fall_turn_sd_rad, "rad", "sd of the turn a fall's get-up gives the body, unknown to odometry",
        "measured on rcssserver3d 0.7.2, type 0, by simspark getup --trials 20 --trace: rms 10.9 deg backwards, 0.6 deg forwards, weighted by robot.back_fall_share (docs/calibration.md); was 0", {0, 3.1416});
  r.Add("back_fall_shift_m", &p.back_fall_shift_m, "m",
        "mean shift backwards along the heading that a fall backwards and its get-up give the body (besides robot.fall_shift_sd_m), carried over the get-up's rise, unknown to odometry",
        std::string(getup_src) + ": 187 back falls over three passes, median 0.159 m back, mean 0.152 (scripts/trace-stats.py getup); was 0 (off) until 0.6.7", {0, 10});
  r.Add("back_fall_share", &p.back_fall_share, "1", "share of the falls that go backwards (drawn for the forms that need it: robot.back_fall_shift_m, robot.lying_*)",
        "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer: 37 of 42 falls began their get-up on the back (falls_back, seeds 2-5, docs/calibration.md); was 0.5", unit);
  r.Add("beam_noise_xy_m", &p.beam_noise_xy_m, "m", "a beam lands uniformly within +- this of the commanded x and y",
        "simspark-measured.md: +-0.05 m", {0, 1});
  r.Add("beam_noise_rad", &p.beam_noise_rad, "rad", "a beam lands uniformly within +- this of the commanded heading",
        "simspark-measured.md: +-10 deg", {0, 3.1416});
  r.Add("lying_torso_offset_m", &p.lying_torso_offset_m, "m",
        "lying after a fall backwards, the torso this far behind where the robot stood, along its turned heading (robot.lying_turn_sd_rad); the camera and the truth's pose follow",
        "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace, seeds 1-10: the monitor's torso against where it last stood upright (tilted under 10 deg), 148 back falls, 0.404 m, sd 0.076 (docs/calibration.md, 0.6.5); 0.33 m measured against the belief until 0.6.5, 0 (off) until 0.6.3", {0, 2});
  r.Add("lying_torso_offset_front_m", &p.lying_torso_offset_front_m, "m", "lying after a fall forwards, the torso this far ahead of where the robot stood",
        "measured the same way: 29 front falls, 0.173 m, sd 0.208 (docs/calibration.md, 0.6.5); robot.lying_torso_offset_m's until 0.6.5", {0, 2});
  r.Add("lying_torso_side_sd_m", &p.lying_torso_side_sd_m, "m", "lying, the torso's place across its turned heading, sd",
        "measured the same way: 0.059 m over the back falls' cycles on the back (docs/calibration.md, 0.6.5); 0.24 m against the belief's heading until 0.6.5, 0 (off) until 0.6.3", {0, 2});
  r.Add("kick_torso_shift_m", &p.kick_torso_shift_m, "m", "kicking, the torso leant this far over the support foot at the kick's middle",
        "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: 0.043 m over 246 kicks (docs/calibration.md); was 0 (off) until 0.6.3", {0, 0.5});
  const char* topple_src = "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace, seeds 1-10 twice (0.6.6 agent): 165 falls, all in kicks, the monitor's torso at the last cycle tilted under 10 deg against the belief, in its heading (robust sds less walking's in quadrature; docs/calibration.md, 0.6.6); 0 (off) until 0.6.6";
  r.Add("topple_torso_shift_m", &p.topple_torso_shift_m, "m",
        "a toppling kick: the torso over the support foot's side by this much when the fall begins (mean); the lying torso's offset starts from there",
        topple_src, {0, 1});
  r.Add("topple_torso_along_sd_m", &p.topple_torso_along_sd_m, "m", "a toppling kick: the torso's place along the heading when the fall begins, sd", topple_src, {0, 1});
  r.Add("topple_torso_across_sd_m", &p.topple_torso_across_sd_m, "m", "a toppling kick: the torso's place across the heading when the fall begins, sd (about robot.topple_torso_shift_m)",
        topple_src, {0, 1});
  r.Add("getup_at_topple", &p.getup_at_topple,
        "a toppling kick's get-up stands the body where its torso began to fall (robot.topple_torso_*), besides robot.back_fall_shift_m and robot.fall_shift_sd_m",
        std::string(getup_src) + ": 71 falls, across median +0.016 m from there, +0.082 from the stand before the kick; off until 0.6.7");
  r.Add("lying_vision", &p.lying_vision, "the camera goes on working while the robot is down, from the lying torso (robot.lying_pitch_*, robot.lying_height_*); off: blind while down",
        "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: the real robot's camera sees the ball in 53 % of its cycles down (lying low, the torso under 0.15 m: 49 % on the back, 26 % on the front; docs/calibration.md, 0.6.4); was off (blind) until 0.6.4");
  r.Add("back_getup_phases", &p.back_getup_phases,
        "a back fall's torso follows the real back get-up's phases (pitch, height, place along the heading by time: the sit-up, the throw down, the snap onto its feet, the squat, the rise) rather than lying at robot.lying_pitch_back_rad until the rise",
        "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace, seeds 1-10 three times (0.6.7 agent): 169 back falls without a retry, the monitor's torso by 0.125 s from the fallen flag, medians (scripts/trace-stats.py getup; docs/calibration.md, 0.6.7); off until 0.6.7");
  r.Add("lying_pitch_back_rad", &p.lying_pitch_back_rad, "rad", "down after a fall backwards, the torso's pitch (forward positive)",
        "measured the same way: the monitor's torso tilt, mean over the first 70 % of 42 back falls' down time (5016 cycles), 74.9 deg (docs/calibration.md, 0.6.4)", {-3.1416, 0});
  r.Add("lying_pitch_front_rad", &p.lying_pitch_front_rad, "rad", "down after a fall forwards, the torso's pitch (past flat: the front get-up's pike)",
        "measured the same way: 8 front falls (2408 cycles), 101.8 deg (docs/calibration.md, 0.6.4)", {0, 3.1416});
  r.Add("lying_height_back_m", &p.lying_height_back_m, "m", "down after a fall backwards, the torso centre's height",
        "measured the same way: 0.090 m over the 42 back falls (docs/calibration.md, 0.6.4)", {0, 1});
  r.Add("lying_height_front_m", &p.lying_height_front_m, "m", "down after a fall forwards, the torso centre's height",
        "measured the same way: 0.134 m over the 8 front falls (docs/calibration.md, 0.6.4)", {0, 1});
  r.Add("lying_turn_sd_rad", &p.lying_turn_sd_rad, "rad", "down, sd of the lying torso's turn from the walking frame's heading (drawn at the fall, undone by the rise; odometry does not see it, the IMU estimate only with robot.imu_sees_unreported_turn)",
        "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: the monitor's torso axis against the belief's heading over the first 60 % of 42 back falls' down time, rms 33.7 deg (docs/calibration.md, 0.6.4); was 0 (off) until 0.6.4", {0, 3.1416});
  r.Add("imu_sees_unreported_turn", &p.imu_sees_unreported_turn,
        "the IMU estimate's yaw carries the turn odometry has not reported yet: a kick's and the lying torso's (the live agent: simspark.unreported_turn)",
        "the live agent's form, SimSpark's gyro being noise-free (docs/calibration.md, 0.6.5); was off");
  r.Add("kick_turn_sd_rad", &p.kick_turn_sd_rad, "rad", "a kick's turn of the body, from the contact to the end: sd of the usual turn",
        "measured in play on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: rms of the 970 of 1007 kicks ended upright "
        "that turned at most 0.1 rad (scripts/trace-stats.py skills, docs/calibration.md); was 0", {0, 3});
  r.Add("kick_big_turn_probability", &p.kick_big_turn_probability, "1", "share of kicks that turn the body far instead (a stumble)",
        "measured the same way: 37 of 1007 kicks turned more than 0.1 rad (docs/calibration.md); was 0", unit);
  r.Add("kick_big_turn_sd_rad", &p.kick_big_turn_sd_rad, "rad", "sd of a far turn",
        "measured the same way: the rms of those 37, 0.51 rad; most turned to the right, the model draws either side (docs/calibration.md); was 0", {0, 3});
  r.Add("getup_time_s", &p.getup_time_s, "s", "time lying plus getting up", "measured on rcssserver3d 0.7.2, type 0, by simspark calibrate (docs/calibration.md): front and back falls; was 3.5", {0, 60});
  r.Add("getup_busy_tail_s", &p.getup_busy_tail_s, "s", "the get-up's last part, up enough that the percept's fallen has cleared, the motion still busy",
        "measured in play on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: the motion busy for 0.80 s (sd 0.24) after the fall's flag cleared, 49 falls (docs/calibration.md, 0.6.4); was 0 until 0.6.4", {0, 60});
  r.Add("getup_retry_probability", &p.getup_retry_probability, "1", "share of the falls whose first get-up fails, down robot.getup_retry_s longer",
        "measured in play on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: 8 of 50 falls lay face down with the head behind where they stood (back falls rolled over) and stayed down 6.02 s, the other 42 2.39 s (docs/calibration.md, 0.6.4); was 0 until 0.6.4", unit);
  r.Add("getup_retry_s", &p.getup_retry_s, "s", "how much longer a fall whose first get-up fails stays down",
        "measured the same way: the difference, 6.02 s down for those 8 against 2.39 s for the other 42 (docs/calibration.md, 0.6.4); was 0 until 0.6.4", {0, 60});
  r.Add("contact_friction", &p.contact_friction, "1", "share of two touching robots' sliding past each other that the contact stops (1: they stick)",
        "SimSpark: every contact has friction mu = dInfinity (simspark-facts.md); added after looking at always-hold episodes (docs/keepaway.md)", unit);
}

bool MotionBusy(const RobotState& s) { return s.kick_timer >= 0 || s.fallen_timer >= 0; }

double DownTime(const RobotState& s, const RobotParams& p) { return p.getup_time_s + s.getup_extra_s; }

bool ShowsFallen(const RobotState& s, const RobotParams& p) {
  return s.fallen_timer >= 0 && s.fallen_timer < DownTime(s, p) - p.getup_busy_tail_s;
}

double GetUpRise(const RobotState& s, const RobotParams& p) {
  if (s.fallen_timer < 0 || p.getup_time_s <= 0) return 0;
  // the rise is the last 40 % of a get-up that stands at the first attempt
  const double rise_s = 0.4 * p.getup_time_s;
  return std::clamp((s.fallen_timer - (DownTime(s, p) - rise_s)) / rise_s, 0.0, 1.0);
}

// The real back get-up by 0.125 s from the fallen flag (robot.back_getup_phases; `scripts/trace-stats.py
// getup`): the monitor's torso pitch (deg, back negative, as the IMU estimate's), its centre's
// height (m) and its place along the heading it stood with (m, from its last upright place),
// medians of 169 back falls without a retry; the walk resumed at 3.04 s (median).
namespace {
struct PhasePoint {
  double t_s, pitch_deg, height_m, along_m;
};
constexpr PhasePoint kBackGetUp[] = {
    {0.0625, -89.3, 0.060, -0.380}, {0.1875, -89.7, 0.062, -0.381}, {0.3125, -84.2, 0.065, -0.379},
    {0.4375, -67.7, 0.091, -0.366}, {0.5625, -48.9, 0.125, -0.351}, {0.6875, -47.8, 0.126, -0.358},
    {0.8125, -62.4, 0.102, -0.390}, {0.9375, -89.4, 0.072, -0.433}, {1.0625, -92.4, 0.067, -0.459},
    {1.1875, -90.6, 0.065, -0.456}, {1.3125, -83.0, 0.066, -0.429}, {1.4375, -35.2, 0.147, -0.362},
    {1.5625, 1.7, 0.160, -0.291},   {1.6875, 20.1, 0.172, -0.245},  {1.8125, 20.0, 0.227, -0.222},
    {1.9375, 14.5, 0.256, -0.197},  {2.0625, 6.1, 0.260, -0.166},   {2.1875, 4.0, 0.266, -0.145},
    {2.3125, 3.8, 0.290, -0.139},   {2.4375, 2.5, 0.325, -0.145},   {2.5625, 1.3, 0.353, -0.144},
    {2.6875, 0.5, 0.366, -0.145}};
constexpr double kBackGetUpEndS = 3.04;  // s, the walk resumed
}  // namespace

BackGetUpPhase BackGetUpAt(const RobotState& s, const RobotParams& p) {
  BackGetUpPhase out;
  if (s.fallen_timer < 0 || !s.fell_back || !p.back_getup_phases || !p.lying_vision || p.getup_time_s <= 0) return out;
  out.valid = true;
  // the phases end with the down time (a retry lies flat first)
  const double t = s.fallen_timer - DownTime(s, p) + kBackGetUpEndS;
  constexpr int n = static_cast<int>(std::size(kBackGetUp));
  const PhasePoint& first = kBackGetUp[0];
  const PhasePoint& last = kBackGetUp[n - 1];
  // off the feet: the place along, 1 lying as it first lies, 0 where the get-up leaves it
  auto off_feet = [&](double along) { return (along - last.along_m) / (first.along_m - last.along_m); };
  if (t <= first.t_s) {
    out.pitch_rad = first.pitch_deg * kDegToRad, out.height_m = first.height_m, out.off_feet = 1;
    return out;
  }
  if (t >= last.t_s) {
    // the last of the rise, to standing when the walk resumes
    out.to_standing = std::clamp((t - last.t_s) / (kBackGetUpEndS - last.t_s), 0.0, 1.0);
    out.pitch_rad = 0, out.height_m = last.height_m, out.off_feet = 0;
    return out;
  }
  int i = 0;
  while (i + 2 < n && kBackGetUp[i + 1].t_s < t) ++i;
  const PhasePoint &a = kBackGetUp[i], &b = kBackGetUp[i + 1];
  const double k = (t - a.t_s) / (b.t_s - a.t_s);
  out.pitch_rad = (a.pitch_deg + (b.pitch_deg - a.pitch_deg) * k) * kDegToRad;
  out.height_m = a.height_m + (b.height_m - a.height_m) * k;
  out.off_feet = off_feet(a.along_m + (b.along_m - a.along_m) * k);
  return out;
}

double TorsoHeight(const RobotState& s, const RobotParams& p, double standing_m) {
  if (s.fallen_timer < 0 || !p.lying_vision) return standing_m;
  if (const BackGetUpPhase b = BackGetUpAt(s, p); b.valid) return b.height_m + (standing_m - b.height_m) * b.to_standing;
  const double lying = s.fell_back ? p.lying_height_back_m : p.lying_height_front_m;
  return lying + (standing_m - lying) * GetUpRise(s, p);
}

double LyingTurn(const RobotState& s, const RobotParams& p) {
  if (s.fallen_timer < 0 || p.getup_time_s <= 0 || s.lying_turn == 0) return 0;
  return s.lying_turn * (1.0 - GetUpRise(s, p));
}

Pose2 TorsoPose(const RobotState& s, const RobotParams& p) {
  Vec2 offset;
  if (s.fallen_timer >= 0 && p.getup_time_s > 0) {
    // on the ground, then back over the feet during the last 40 % of the get-up (a back fall: as
    // the real back get-up's phases carry it)
    const BackGetUpPhase b = BackGetUpAt(s, p);
    const double down = b.valid ? b.off_feet : 1.0 - GetUpRise(s, p);
    // the lying torso twisted from the walking frame's heading (undone by the rise), its offset
    // turned with it
    const double turn = LyingTurn(s, p);
    offset = Rotate(s.lying_offset, turn) * down;
    if (s.lying_turn != 0) return {ToGlobal(s.pose, offset), NormalizeAngle(s.pose.theta + turn)};
  } else if (s.kick_timer >= 0 && p.kick_torso_shift_m > 0 && p.kick_duration_s > 0) {
    // leant over the support foot, the other one's side from the kicking foot
    const double side = s.kick.foot == Foot::kRight ? 1.0 : -1.0;
    offset = {0, side * p.kick_torso_shift_m * std::sin(kPi * std::min(1.0, s.kick_timer / p.kick_duration_s))};
  }
  if (offset.x == 0 && offset.y == 0) return s.pose;
  return {ToGlobal(s.pose, offset), s.pose.theta};
}

// Moves v towards target by at most max_step.
static double Approach(double v, double target, double max_step) {
  return v + std::clamp(target - v, -max_step, max_step);
}

RobotStepFactors MakeRobotStepFactors(const RobotParams& p, double dt_s) {
  RobotStepFactors f;
  f.dt_s = dt_s;
  f.drift = {std::exp(-dt_s / p.motion_drift_tau_s), 0};
  f.drift.k = std::sqrt(1 - f.drift.a * f.drift.a);
  f.imu = {std::exp(-dt_s / p.imu_error_tau_s), 0};
  f.imu.k = std::sqrt(1 - f.imu.a * f.imu.a);
  return f;
}

// One step of an Ornstein-Uhlenbeck process with stationary sd `sd`.
static double OuStep(double x, double sd, const RobotStepFactors::Ou& f, Rng& rng) {
  if (sd == 0) return f.a * x;
  return f.a * x + sd * f.k * rng.Normal();
}

double WalkEffort(const RobotState& s, const RobotParams& p) {
  return std::clamp(std::max({std::abs(s.vel_body.x) / p.max_forward_mps, std::abs(s.vel_body.y) / p.max_side_mps,
                              std::abs(s.omega) / p.max_turn_rps}),
                    0.0, 1.0);
}

void StepRobot(RobotState& s, const RobotParams& p, const Command& cmd, double dt_s, Rng& rng) {
  StepRobot(s, p, cmd, MakeRobotStepFactors(p, dt_s), rng);
}

void StepRobot(RobotState& s, const RobotParams& p, const Command& cmd, const RobotStepFactors& f, Rng& rng) {
  const double dt_s = f.dt_s;
  // neck: joint speeds persist until changed, clamped to the motor limit and the joint range
  s.neck_yaw_speed = std::clamp(cmd.neck_yaw_speed_rps, -p.neck_max_speed_rps, p.neck_max_speed_rps);
  s.neck_pitch_speed = std::clamp(cmd.neck_pitch_speed_rps, -p.neck_max_speed_rps, p.neck_max_speed_rps);
  s.neck_yaw = std::clamp(s.neck_yaw + s.neck_yaw_speed * dt_s, -p.neck_yaw_max_rad, p.neck_yaw_max_rad);
  s.neck_pitch = std::clamp(s.neck_pitch + s.neck_pitch_speed * dt_s, p.neck_pitch_min_rad, p.neck_pitch_max_rad);

  // walk target: zero while a motion runs
  WalkCommand w = MotionBusy(s) ? WalkCommand{} : cmd.walk;
  w.vx_mps = std::clamp(w.vx_mps, -p.max_backward_mps, p.max_forward_mps);
  w.vy_mps = std::clamp(w.vy_mps, -p.max_side_mps, p.max_side_mps);
  w.omega_rps = std::clamp(w.omega_rps, -p.max_turn_rps, p.max_turn_rps);
  if (s.fallen_timer >= 0) s.vel_body = {}, s.omega = 0;
  s.vel_body.x = Approach(s.vel_body.x, w.vx_mps, p.accel_mps2 * dt_s);
  s.vel_body.y = Approach(s.vel_body.y, w.vy_mps, p.accel_mps2 * dt_s);
  s.omega = Approach(s.omega, w.omega_rps, p.turn_accel_rps2 * dt_s);

  // how hard the robot is walking, 0..1, drives sway and IMU error
  const double effort = WalkEffort(s, p);

  // true motion: the plan scaled by slip and shifted by slowly varying drift
  s.drift.x = OuStep(s.drift.x, p.motion_drift_sd_mps * effort, f.drift, rng);
  s.drift.y = OuStep(s.drift.y, p.motion_drift_sd_mps * effort, f.drift, rng);
  s.turn_drift = OuStep(s.turn_drift, p.motion_turn_drift_sd_rps * effort, f.drift, rng);
  const double scale = effort > 0 ? 1.0 + p.motion_scale_sd * rng.Normal() : 1.0;
  const Vec2 true_v = s.vel_body * (scale * p.motion_scale_mean) + s.drift;
  const double true_w = s.omega * (scale * p.motion_turn_scale_mean) + s.turn_drift;
  const double dth = true_w * dt_s;
  // integrate along the arc's mid heading
  s.pose.p += Rotate(true_v * dt_s, s.pose.theta + dth / 2);
  s.pose.theta = NormalizeAngle(s.pose.theta + dth);

  // odometry: the walk engine's plan, with its own small error
  // (the half-step turn is a few milliradians: its rotation to second order)
  const double h = s.omega * dt_s / 2, ch = 1 - h * h / 2;
  const Vec2 plan_body{(ch * s.vel_body.x - h * s.vel_body.y) * dt_s, (h * s.vel_body.x + ch * s.vel_body.y) * dt_s};
  const double on = effort > 0 ? 1.0 + p.odometry_noise_sd * rng.Normal() : 1.0;
  s.odometry = {plan_body.x * on, plan_body.y * on, s.omega * dt_s * on};
  // what a motion turned, once the walk resumes (the gyro's reading: exact)
  if (s.skill_turn != 0 && !MotionBusy(s)) {
    s.odometry.dtheta_rad += s.skill_turn;
    s.skill_turn = 0;
  }

  // torso sway with the gait, and the IMU estimate's error
  if (effort > 0.02) s.gait_phase = std::fmod(s.gait_phase + 2 * kPi * p.step_frequency_hz * dt_s, 2 * kPi);
  // sines of the gait phase and its shifts, by the angle-addition formulas
  double sp, cp;
  SinCos(s.gait_phase, &sp, &cp);
  auto shifted = [&](double sin_a, double cos_a) { return sp * cos_a + cp * sin_a; };
  const double s2p = 2 * sp * cp, c2p = cp * cp - sp * sp;
  s.sway.roll_rad = p.sway_roll_rad * effort * sp;
  s.sway.pitch_rad = p.sway_pitch_rad * effort * s2p;
  s.sway.yaw_rad = p.sway_yaw_rad * effort * shifted(0.479425538604203, 0.8775825618903728);  // phase + 0.5
  // the IMU estimate's error: slow drift, a part that follows the gait, and fast noise
  const double drift_sd = p.imu_error_standing_rad + p.imu_drift_walking_rad * effort;
  s.imu_drift.roll_rad = OuStep(s.imu_drift.roll_rad, drift_sd, f.imu, rng);
  s.imu_drift.pitch_rad = OuStep(s.imu_drift.pitch_rad, drift_sd, f.imu, rng);
  s.imu_drift.yaw_rad = OuStep(s.imu_drift.yaw_rad, drift_sd, f.imu, rng);
  const double gait = p.imu_error_walking_rad * effort, fast = p.imu_error_noise_rad * effort;
  const double fr = fast > 0 ? fast * rng.Normal() : 0, fp = fast > 0 ? fast * rng.Normal() : 0,
               fy = fast > 0 ? fast * rng.Normal() : 0;
  s.imu_error.roll_rad = s.imu_drift.roll_rad + gait * shifted(0.8414709848078965, 0.5403023058681398) + fr;  // phase + 1
  s.imu_error.pitch_rad =
      s.imu_drift.pitch_rad + gait * 0.5 * (s2p * -0.4161468365471424 + c2p * 0.9092974268256817) + fp;  // 2 phase + 2
  s.imu_error.yaw_rad = s.imu_drift.yaw_rad + gait * shifted(0.5984721441039564, -0.8011436155469337) + fy;  // phase + 2.5
  // the estimate leans against the walk's direction, in proportion to its speed
  s.imu_error.pitch_rad -= p.imu_lean_forward_rad * (s.vel_body.x / p.max_forward_mps);
  s.imu_error.roll_rad -= p.imu_lean_side_rad * (s.vel_body.y / p.max_side_mps);
  // down: the torso lies pitched back or forward, and the get-up's rise brings it upright
  if (s.fallen_timer >= 0 && p.lying_vision) {
    const double lying = s.fell_back ? p.lying_pitch_back_rad : p.lying_pitch_front_rad;
    const BackGetUpPhase b = BackGetUpAt(s, p);
    s.sway = {0, b.valid ? b.pitch_rad : lying * (1.0 - GetUpRise(s, p)), 0};
  }

  // motion timers
  if (s.kick_timer >= 0) {
    // after the contact the body turns evenly by the kick's turn until the end
    if (s.kick_turn != 0 && s.kick_contact_done && p.kick_duration_s > p.kick_contact_s) {
      const double left = p.kick_duration_s - std::max(p.kick_contact_s, s.kick_timer);
      const double d = s.kick_turn * std::clamp(dt_s, 0.0, std::max(0.0, left)) / (p.kick_duration_s - p.kick_contact_s);
      s.pose.theta = NormalizeAngle(s.pose.theta + d);
      s.skill_turn += d;
    }
    s.kick_timer += dt_s;
    if (s.kick_timer >= p.kick_duration_s) s.kick_timer = -1, s.kick_contact_done = false;
  }
  if (s.fallen_timer >= 0) {
    // the get-up's rise carries the body, slowly, to where the get-up puts its feet
    const double rise_before = GetUpRise(s, p);
    s.fallen_timer += dt_s;
    if (s.fallen_timer >= DownTime(s, p)) {
      // up again: the body lay where it fell, and the get-up put its feet elsewhere
      s.pose.p += s.getup_shift * (1.0 - rise_before);
      s.fallen_timer = -1;
      s.pose.theta = NormalizeAngle(s.pose.theta + s.getup_turn);
      s.getup_shift = {};
      s.getup_turn = 0;
      s.getup_extra_s = 0;
    } else {
      s.pose.p += s.getup_shift * (GetUpRise(s, p) - rise_before);
    }
  }
  if (!MotionBusy(s) && cmd.kick) {
    s.kick_timer = 0;
    s.kick_turn = 0;
    s.kick_fall_at_s = -1;
    s.kick_contact_done = false;
    s.kick = *cmd.kick;
  }
}

}  // namespace ka::sim
