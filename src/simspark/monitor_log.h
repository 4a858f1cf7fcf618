// Writing the monitor protocol (reference/nao-motion-facts.md §6): the
// messages rcssserver3d 0.7.2 sends on port 3200 and records in its
// sparkmonitor.log, one message per line, so that RoboViz can replay an
// embedded episode and MonitorScene (monitor.h) reads it back.
//
// The first message, and the first after Restart or after the set of robots
// changed, is a full frame: every game-state predicate, `(RSG 0 1)`, and the
// whole scene graph (lights, field, goals, corner flags, the ball, then one
// Nao per robot with the server's node order, meshes models/naobody0.obj ...
// and materials matNum<N>, matLeft / matRight). Every other message is a
// diff: `(time T)` and any changed predicate, `(RDS 0 1)`, and the same tree
// of bare nodes with an SLT only where the printed matrix changed. Numbers
// are printed as the server prints them, 6 significant digits.
//
// The embedded robots are rigid: the limbs keep the standing pose (the
// offsets of nao.rsg as the real server recorded them) around a torso that
// follows the walking frame, its sway, and lies on its side while fallen; the
// head follows the neck yaw and pitch.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "geometry/geometry.h"
#include "sim/io/percept.h"
#include "simspark/perceptors.h"

namespace ka::simspark {

struct MonitorRobotState {
  Side side = Side::kLeft;
  int unum = 1;                   // 1..11, shown as matNum<unum>
  Pose2 pose;                     // the walking frame on the ground; theta = heading of the robot's forward axis
  double torso_height_m = 0.382;  // m, torso centre above the ground when standing
  sim::TorsoOrientation torso;    // relative to the walking frame
  double neck_yaw_rad = 0, neck_pitch_rad = 0;  // pitch positive looking up
  bool lying = false;             // fallen: drawn lying on its side
};

struct MonitorFrame {
  double time_s = 0;              // the game clock, (time T)
  ServerPlayMode play_mode = ServerPlayMode::kPlayOn;
  int score_left = 0, score_right = 0;
  Vec3 ball_m;                    // ball centre, field frame
  std::vector<MonitorRobotState> robots;
};

// The game-state predicates of a full frame.
struct MonitorLogParams {
  double field_length_m = 21.0, field_width_m = 14.0;  // m
  double goal_width_m = 2.1, goal_height_m = 0.8;       // m
  double goal_depth_m = 0.6;                             // m, GoalDepth (rcssserver3d 0.7.2)
  double ball_radius_m = 0.042, ball_mass_kg = 0.026;
  std::string team_left = "Left", team_right = "Right";
};

class MonitorLogWriter {
 public:
  explicit MonitorLogWriter(MonitorLogParams p) : p_(std::move(p)) {}
  // The monitor message describing `f`, without a line end.
  std::string Message(const MonitorFrame& f);
  // The next message is a full frame.
  void Restart() { full_next_ = true; }

 private:
  MonitorLogParams p_;
  bool full_next_ = true;
  std::vector<std::pair<Side, int>> robots_;  // of the latest full frame
  std::vector<std::string> last_slt_;         // every dynamic transform's SLT as last written
  ServerPlayMode last_mode_ = ServerPlayMode::kUnknown;
  int last_score_left_ = -1, last_score_right_ = -1;
};

// Where the beliefs file of a log goes (keepaway3d's own, docs/viewer.md):
// the log's name without .gz and .log, plus .beliefs.csv.
std::string BeliefsPath(const std::string& log_path);

// A log's fingerprint (FNV-1a 64 of its text, 16 hex digits): a beliefs
// file names the log it belongs to by it.
std::string MonitorLogDigest(std::string_view log_text);

// A number as the server prints it: %g with 6 significant digits, tiny values as 0.
std::string FormatMonitorNumber(double v);

}  // namespace ka::simspark
