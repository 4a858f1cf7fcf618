// `simspark getup` and `simspark kick`: the get-ups and the kick measured
// on the real server (RunSimsparkBody), the monitor's truth only for the
// measurement. The robot's motions act on its own sensors: the fall
// detector and the get-up read ACC and GYR; the kick is placed by the
// trainer, the ball put at rest in the kick zone.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/status.h"
#include "exp/config.h"
#include "exp/simspark_live.h"
#include "motion/getup.h"
#include "motion/keyframe.h"
#include "motion/kick.h"

namespace ka::exp {

// The server's standing rule (soccerruleaspect.cpp; nao-motion-facts.md 2.5).
inline constexpr double kNotStandingTorsoM = 0.25;  // m, torso centre below: not standing
inline constexpr double kStandAgainHoldS = 0.5;     // s, at or above it this long: standing again

// `simspark getup`: trials of an honest fall (a leaning pose tips the robot
// over) noticed by the fall detector, then the get-up.
struct GetUpProbeOptions {
  live::ServerOptions server;
  int robot_type = 0;
  motion::GetUpFrom from = motion::GetUpFrom::kFront;  // the side it is tipped to
  int trials = 10;
  double timeout_s = 10;       // s from the fall without standing: a failed trial (the robot is then re-beamed)
  double stand_check_s = 1.5;  // s the robot must stay up after the get-up ends
  std::optional<motion::KeyframeMotion> motion;  // replaces the get-up's key frames (tuning)
  bool trace = false;          // one line a cycle on stderr: phase, the monitor's torso, ACC
  // deg; > 0: each push's hip and ankle pitch moved by a uniform draw in +-jitter, its hip roll by
  // +-jitter/2, and the stand before it lengthened by up to 0.5 s, so that falls differ (a fresh
  // server repeats the same pushes' falls); 0: every push alike
  double push_jitter_deg = 0;
  std::uint64_t seed = 1;      // of the jitter
};
struct GetUpTrial {
  bool fell = false;            // the push tipped it over (monitor)
  std::string detected;         // how the fall detector said it lay
  std::string chosen;           // the get-up it ran
  double detect_delay_s = -1;   // s, from the monitor's fall (torso < 0.25 m) to the detector's
  double time_to_stand_s = -1;  // s, from the fall to the torso back at >= 0.25 m for good; -1: never
  bool stood = false;           // the server's rule: >= 0.25 m held 0.5 s, and still up at the check
  int attempts = 0;             // get-ups started
  double final_torso_z_m = 0;   // m, at the trial's end
};
struct GetUpProbeResult {
  std::vector<GetUpTrial> trials;
  double sim_seconds = 0, wall_seconds = 0;
};
Result<GetUpProbeResult> RunGetUpProbe(const Config& config, const GetUpProbeOptions& opt);
nlohmann::json GetUpProbeJson(const GetUpProbeResult& r, const GetUpProbeOptions& opt);
std::string FormatGetUpProbe(const GetUpProbeResult& r);

// `simspark kick`: the robot stands, the trainer puts the ball at rest in
// the kick zone (plus an offset, torso frame), the kick runs, the ball's
// rest point gives distance and direction.
struct KickProbeOptions {
  live::ServerOptions server;
  int robot_type = 0;
  motion::Side foot = motion::Side::kRight;
  int trials = 10;
  double offset_x_m = 0, offset_y_m = 0;  // m, the ball off the zone's centre, torso frame
  std::vector<Vec2> offsets;              // m, per trial in turn instead (trial i: offsets[i % size])
  double miss_below_m = 0.5;              // m, a ball moved less than this is a miss; ours
  std::optional<motion::KeyframeMotion> motion;  // replaces the kick's key frames (tuning)
};
struct KickTrial {
  double offset_x_m = 0, offset_y_m = 0;  // m, the ball put this far off the zone's centre, torso frame
  double ball_x_m = 0, ball_y_m = 0;  // m, the ball at the kick's start, torso frame (truth)
  double contact_s = -1;              // s, from the kick's start to the ball moving 0.02 m; -1: never
  double duration_s = 0;              // s, from the kick's start to its end
  bool placed = true;                 // false: the ball could not be put there (the foot in the way), not kicked
  double distance_m = 0;              // m, start to rest
  double direction_rad = 0;           // rad, start to rest, torso frame at the kick's start
  bool miss = false;
  bool fell = false;                  // the robot fell during the kick or the roll
};
struct KickProbeResult {
  std::vector<KickTrial> trials;
  double sim_seconds = 0, wall_seconds = 0;
};
Result<KickProbeResult> RunKickProbe(const Config& config, const KickProbeOptions& opt);
nlohmann::json KickProbeJson(const KickProbeResult& r, const KickProbeOptions& opt);
std::string FormatKickProbe(const KickProbeResult& r);

// Key frames from JSON for tuning: {"name": .., "frames": [{"pose": {..}, "move_s": .., "hold_s": ..,
// "wait_stable_max_s": .., "balance": .., "wait_pitch_max_s": .., "wait_pitch_below_deg": .., "branch_to": ..,
// "branch_pitch_above_deg": .., "ends": ..}]}; a pose has neck_yaw, neck_pitch and left_arm / right_arm / left_leg /
// right_leg (or arms / legs for both) with PoseDeg's field names, degrees.
Result<motion::KeyframeMotion> KeyframeMotionFromJson(const std::string& text);
nlohmann::json KeyframeMotionJson(const motion::KeyframeMotion& m);

}  // namespace ka::exp
