// What `keepaway3d view` shows, decoded: a monitor log (the embedded
// simulator's or a real server's, simspark/monitor.h) as one frame per
// message, and optionally the beliefs file written beside an embedded log
// (exp/monitor_recording.h, docs/viewer.md).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"
#include "geometry/geometry.h"
#include "simspark/perceptors.h"

namespace ka::viewer {

struct RobotFrame {
  double x = 0, y = 0, theta = 0;  // torso centre on the ground, heading of the forward axis
  double head_yaw = 0;             // field frame; the torso's heading when the log has no head
  bool lying = false;              // the torso is low or tipped over
  bool present = false;            // the robot is in this frame's scene
};

struct RobotTrack {
  simspark::Side side = simspark::Side::kNone;
  int unum = 0;
  std::vector<RobotFrame> frames;  // one per log frame
};

struct Replay {
  double field_length_m = 0, field_width_m = 0, goal_width_m = 2.1;  // from the full frames' predicates
  std::string team_left, team_right;
  std::vector<double> time_s;      // per frame, the log's (time T)
  std::vector<Vec3> ball_m;        // per frame
  std::vector<RobotTrack> robots;  // every robot that appears, in order of appearance
  std::string digest;              // simspark::MonitorLogDigest of the text
};

// Decodes a monitor log's text. A text that does not start with a full
// monitor frame is "not a monitor log"; a line that does not parse (a log cut
// off mid-line) names its line number.
Result<Replay> DecodeMonitorLog(std::string_view text);

struct BeliefRow {
  int frame = 0;        // index into Replay::time_s
  int robot = 0;        // index into Replay::robots
  double self_x = 0, self_y = 0, self_theta = 0;
  double cone_yaw = 0;
  bool seen = false;
  std::string role, decision, control;
  int target = -1;
  std::vector<std::optional<Vec2>> est;  // per Beliefs::trackers
};

struct Beliefs {
  std::vector<std::string> trackers;
  double cone_half_angle_rad = 1.0471975511965976;
  std::optional<std::array<double, 4>> region;  // x0 y0 x1 y1
  std::vector<std::pair<double, std::string>> episodes;  // start time, label
  std::vector<BeliefRow> rows;
};

// Reads a beliefs file against the log it must belong to (its digest and its
// frames' times and robots); another log's beliefs are an error.
Result<Beliefs> ReadBeliefs(std::string_view text, const Replay& replay);

}  // namespace ka::viewer
