// `simspark calibrate`: the embedded robot's parameters (sim::RobotParams,
// the robot.* keys) measured on the real server with our own Nao, under
// the definitions the embedded simulator uses (docs/calibration.md).
//
// One battery on one sync-mode server, part after part, each a motion
// probe driving every hinge, the monitor's truth only for the measurement:
// - walk: each direction at the commands keepaway gives (far beyond the
//   walk's limits, so the walk saturates), and standing: speed, the ramp,
//   true motion against odometry, the torso's sway and the IMU estimate's
//   error;
// - kick: the ball on a grid of offsets around the kick zone (the zone and
//   the misses), then at random places inside the zone the skills aim for
//   (distance and direction, duration, kicker falls);
// - contact: a robot walking into a standing one, into one standing
//   across its path, and two walking into each other;
// - get-up: falls to the front and to the back (RunGetUpProbe).
// What a part that could not run leaves out is named in `failed`; the
// parts measured before are kept.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/status.h"
#include "exp/config.h"
#include "exp/simspark_skills.h"
#include "live/session.h"
#include "motion/walk.h"

namespace ka::exp {

struct CalibrateOptions {
  live::ServerOptions server;
  int robot_type = 0;
  int trials = 3;          // per walk direction and per contact setup; kicks 10x, falls 5x per side
  std::uint64_t seed = 1;  // the kicks' random ball places
  double walk_s = 8;       // s of walking per walk trial
  double stand_s = 5;      // s of standing measured (the IMU's standing error)
  double contact_s = 5;    // s a contact trial goes on after the robots meet
  std::vector<std::string> parts = {"walk", "kick", "contact", "getup"};  // which to run, in this order
};
// The parts' names, for checking --parts.
const std::vector<std::string>& CalibrationParts();

// One cycle of a walk trial, the monitor's truth beside the robot's own belief.
struct WalkSample {
  double t_s = 0;          // s since the command started (negative: standing before it)
  Pose2 truth;             // the torso's ground pose (monitor)
  double roll_rad = 0, pitch_rad = 0;          // the torso's true tilt (monitor), heading frame
  double imu_roll_rad = 0, imu_pitch_rad = 0;  // the IMU estimate's
  Pose2 odometry;          // the walk's odometry composed since the command started
};
struct WalkTrial {
  std::string name;  // standing, forward, backward, left, right, turn_left, turn_right
  motion::WalkRequest command;
  std::vector<WalkSample> samples;
  bool fell = false;
};

struct ContactTrial {
  std::string setup;          // into_standing, into_crossing, head_on
  bool met = false;           // the torsos came within kContactDistanceM
  double closing_mps = 0;     // m/s, the closing speed over the 0.4 s before they met
  double min_distance_m = 0;  // m, the torso centres' closest
  int impact_falls = 0;       // robots down within 1 s of meeting
  int push_falls = 0;         // robots down later, while still pressed together
  double pushing_s = 0;       // robot-seconds upright and pressed together after the first second
  double pushed_m = 0;        // m, how far the walked-into robot moved
};
// Torso centres closer than this are in contact (ours: a robot walking into
// a standing one was held at 0.27 m, its arms and shoulders touching).
inline constexpr double kContactDistanceM = 0.30;

// One measured parameter against the current default.
struct Estimate {
  std::string key;          // the parameter's key (robot.*)
  double value = 0;         // the measured value, in the parameter's unit
  double spread = 0;        // its sd over trials (or windows), same unit
  long long n = 0;          // sample size
  double previous = 0;      // the default before
  std::string how;          // how it was measured
  bool adopt = true;        // false: reported only (the model cannot take it, or too few samples)
};

struct CalibrationResult {
  std::vector<WalkTrial> walks;  // standing first
  KickProbeResult kick_grid, kick_zone;
  Vec2 kick_centre;              // m, the kick zone's centre the kicks were aimed at (torso frame, right foot)
  std::vector<ContactTrial> contacts;
  GetUpProbeResult getup_front, getup_back;
  std::string failed;            // the part that could not run and why; empty: all ran
  double sim_seconds = 0, wall_seconds = 0;
};

CalibrationResult RunCalibration(const Config& config, const CalibrateOptions& opt);

// The parameters from the measurements; `base` gives the previous values.
std::vector<Estimate> EstimateRobot(const CalibrationResult& r, const sim::RobotParams& base);
// Statistics of the battery beyond the parameters (odometry error per
// metre and per radian, speeds per direction, get-up success, ...).
nlohmann::json CalibrationStatistics(const CalibrationResult& r);

// Writes calibration.toml, summary.json, table.md, the raw trials
// (walk.csv, kicks.csv, contacts.csv, getups.csv) and, with gnuplot,
// walk_speed.png and kick.png into `dir`.
Status WriteCalibration(const std::string& dir, const CalibrationResult& r, const std::vector<Estimate>& est,
                        const CalibrateOptions& opt, const nlohmann::json& metadata);

}  // namespace ka::exp
