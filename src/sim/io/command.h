// What an agent sends back each cycle. The simulator applies it with
// SimSpark's action latency (a reply to the message of cycle n acts in n+2).
#pragma once

#include <optional>
#include <string>

namespace ka::sim {

// Target walk velocity in the torso frame; the walk engine limits speed
// and acceleration.
struct WalkCommand {
  double vx_mps = 0;      // forward
  double vy_mps = 0;      // to the left
  double omega_rps = 0;   // counter-clockwise
};

enum class Foot : std::uint8_t { kLeft, kRight };

// Starts a kick motion. The ball must be in the kick zone in front of the
// foot when the foot swings through, or the kick misses or goes off-line.
struct KickCommand {
  Foot foot = Foot::kRight;
  double direction_rad = 0;  // desired ball direction in the torso frame
  double distance_m = 0;     // desired rolling distance
};

struct Command {
  WalkCommand walk;
  double neck_yaw_speed_rps = 0;    // joint velocity, as SimSpark's he1
  double neck_pitch_speed_rps = 0;  // he2
  std::optional<KickCommand> kick;
  std::optional<std::string> say;   // SimSpark rules: <= 20 chars in 0x21-0x7E, no parentheses
};

}  // namespace ka::sim
