// What a live run keeps: each agent cycle as its trackers saw it, the counts
// of what the server sent, and the monitor's ground truth over game time.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "geometry/geometry.h"
#include "simspark/monitor.h"

namespace ka::live {

// One agent cycle, as the trackers saw it.
struct CycleRecord {
  double now_s = 0;        // simulation time, (time (now ...))
  double game_time_s = 0;  // game clock, GS t
  bool seen = false;       // a ball percept this cycle
  bool in_view = false;    // the latest camera frame (at most one frame period old) saw the ball
  bool scoring = false;    // from the first sighting on
  Vec2 meas_m;             // the measurement, torso frame (when seen)
  std::vector<Vec2> est_m; // per tracker, torso frame (0,0 while invalid)
  std::optional<Pose2> self;  // the agent's own belief of its pose (field frame), when it localises
  bool fallen = false, motion_busy = false;  // the body: lying; a kick or a get-up running
  // the landmarks of this cycle's camera frame, placed in the torso frame with the camera pose the
  // agent believed (sim::Landmark ids); only upright, with no kick or get-up running, when the
  // localiser may take them
  std::vector<std::pair<int, Vec2>> landmarks_m;
};

// Counts of what the server sent.
struct SessionCounts {
  long long messages = 0, see_messages = 0, ball_percepts = 0, hear_messages = 0, parse_errors = 0;
  long long unknown_predicates = 0;
  long long bad_see_objects = 0;  // See objects of the wrong form (the server's nan lines), skipped
  long long fallen_cycles = 0;    // cycles the robot's own accelerometer said it was lying
  long long falls = 0;            // times it went from upright to lying
  long long says_dropped = 0;     // say messages not sent: characters the server's parser cuts (simspark::ValidateSay)
};

// The monitor's ground truth over game time.
class TruthTimeline {
 public:
  struct Sample {
    double time_s = 0;  // game clock
    Vec3 ball;
    std::vector<simspark::RobotTruth> robots;
  };
  // Records the scene's state after a monitor message (the game clock must
  // run: samples at time 0, before kick-off, cannot be placed in time and
  // are skipped; a repeated time replaces the earlier sample).
  void Add(const simspark::MonitorScene& scene) { Add(scene, scene.Robots()); }
  // The same with the scene's robots already found.
  void Add(const simspark::MonitorScene& scene, std::vector<simspark::RobotTruth> robots);
  const std::vector<Sample>& samples() const { return samples_; }
  // The ball at `t`, linearly interpolated between neighbouring samples at
  // most `max_gap_s` apart; nullopt outside.
  std::optional<Vec3> BallAt(double t, double max_gap_s = 0.1) const;
  // The robot's pose in the sample nearest to `t` (within max_gap_s).
  std::optional<Pose2> RobotAt(simspark::Side side, int unum, double t, double max_gap_s = 0.1) const;

 private:
  std::vector<Sample> samples_;
};

}  // namespace ka::live
