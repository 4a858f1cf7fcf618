// The agent side of a SimSpark session, shared by replay and the live
// commands: decode each server message into the simulator's percept types,
// run every tracker on the ball percepts, keep the head on the ball, and
// keep a per-cycle record; plus the monitor's ground truth over time and the
// evaluation of the trackers against it in the `track` form.
//
// Frames: the trackers live in the torso (walking) frame of a standing robot
// (odometry zero). For scoring, estimates are taken to the field frame with
// the robot's TRUE pose from the monitor — not a self-localisation — so the
// errors are the trackers' own.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/params.h"
#include "core/status.h"
#include "exp/config.h"
#include "exp/simspark_head.h"
#include "exp/track_experiment.h"
#include "simspark/monitor.h"
#include "simspark/perceptors.h"
#include "simspark/sim_percepts.h"
#include "track/tracker.h"

namespace ka::exp {


// One agent cycle, as the trackers saw it.
struct CycleRecord {
  double now_s = 0;        // simulation time, (time (now ...))
  double game_time_s = 0;  // game clock, GS t
  bool seen = false;       // a ball percept this cycle
  bool in_view = false;    // the latest camera frame (at most one frame period old) saw the ball
  bool scoring = false;    // from the first sighting on
  Vec2 meas_m;             // the measurement, torso frame (when seen)
  std::vector<Vec2> est_m; // per tracker, torso frame (0,0 while invalid)
};

// Counts of what the server sent.
struct SessionCounts {
  long long messages = 0, see_messages = 0, ball_percepts = 0, hear_messages = 0, parse_errors = 0;
  long long unknown_predicates = 0;
  long long bad_see_objects = 0;  // See objects of the wrong form (the server's nan lines), skipped
  long long fallen_cycles = 0;    // cycles the robot's own accelerometer said it was lying
  long long falls = 0;            // times it went from upright to lying
};

class SimsparkAgent {
 public:
  // Every tracker of track::TrackerNames() with the configuration's
  // parameters; the percept conversion and the neck control are the
  // configuration's `simspark.*` and `head.*`.
  static Result<std::unique_ptr<SimsparkAgent>> Make(const Config& config);

  // Takes one server message. A message that does not decode is counted
  // and returns its error; the agent's state is unchanged by it, and the
  // caller may go on (the next reply repeats the last good state's).
  Status OnMessage(std::string_view message);

  // The effector reply to the last message: neck joint speeds (and (syn)).
  std::string Reply(bool sync) const;

  const std::vector<std::string>& tracker_names() const { return names_; }
  const SessionCounts& counts() const { return counts_; }
  const std::vector<CycleRecord>& cycles() const { return cycles_; }
  const simspark::AgentMessage& last() const { return msg_; }
  const sim::Percepts& percepts() const { return percepts_; }
  // From the first GS that names them.
  simspark::Side side() const { return side_; }
  int unum() const { return unum_; }
  std::vector<long long> divergence_resets() const;
  std::vector<long long> jump_resets() const;
  std::vector<long long> rejected() const;
  // Own team name, for the teammate flags of players and hear (optional).
  void set_team(std::string team) { team_ = std::move(team); }
  // Ball percepts as sent, for percepts.csv: now, distance, horizontal, vertical.
  const std::vector<std::array<std::string, 4>>& ball_rows() const { return ball_rows_; }

 private:
  SimsparkAgent() = default;

  Config config_;
  std::vector<std::string> names_;
  std::vector<std::unique_ptr<track::BallTracker>> trackers_;
  simspark::SexpDoc doc_;
  simspark::AgentMessage msg_, scratch_;
  sim::Percepts percepts_;
  SessionCounts counts_;
  std::vector<CycleRecord> cycles_;
  std::vector<std::array<std::string, 4>> ball_rows_;
  std::string team_;
  simspark::Side side_ = simspark::Side::kNone;
  int unum_ = 0;
  std::optional<double> last_now_;
  double last_frame_s_ = -1e9, last_seen_s_ = -1e9;
  bool in_view_ = false, scoring_ = false;
  // the ball direction in the torso frame at the last sighting (for the neck)
  double seen_yaw_rad_ = 0, seen_pitch_rad_ = 0;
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

struct EvaluationOptions {
  // s, added to an agent's game time to find the monitor sample describing
  // the same instant; measured on the fixtures (docs/simspark.md)
  double truth_time_offset_s = 0.0;
  bool keep_series = true;
  // Game times at which the trainer placed the ball (ascending); the cycles
  // in [t, t + exclude_after_placement_s) are not scored: the truth there
  // is interpolated across the jump and no camera frame has seen the new
  // ball yet (standing.exclude_after_placement_s).
  std::vector<double> placements_s;
  double exclude_after_placement_s = 0.0;
};

// True when game time `t` falls in a window after one of the ascending
// `placements` (half-open, `window_s` long).
bool InPlacementWindow(const std::vector<double>& placements, double window_s, double t);

// How long the agent took to see each placed ball: from the placement to
// its first sighting of the new ball (a measurement, placed with the true
// robot pose, within 0.3 m of the true ball), before the next placement.
struct BallSearchStats {
  long long placed = 0, found = 0;
  double mean_s = 0, median_s = 0, max_s = 0;  // over the balls found
};
BallSearchStats SearchStats(const SimsparkAgent& agent, const TruthTimeline& truth, const std::vector<double>& placements_s);

// Scores every tracker of `agent` against the truth: one RunOutcome in the
// form of `track` (global errors with the true robot pose; in-view errors).
RunOutcome Evaluate(const SimsparkAgent& agent, const TruthTimeline& truth, const EvaluationOptions& opt);

}  // namespace ka::exp
