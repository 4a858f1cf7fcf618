// `keepaway3d track`: the paper's Table I and Figures 1-2. One agent plays
// the default soccer behaviour until a goal (or stands and watches rolled
// balls, the real-server measurement's setup); every tracker sees the
// identical percept stream; errors are measured against the true ball.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/status.h"
#include "env/soccer_env.h"
#include "exp/config.h"
#include "exp/monitor_recording.h"

namespace ka::exp {

struct TrackOptions {
  int runs = 15;                  // the paper: 15 test runs
  std::uint64_t seed = 1;
  int seeds = 1;                  // root seeds seed, seed+1, ..., each with `runs` runs (the command's default: 5)
  int threads = 1;
  std::string scenario = "soccer";  // or "standing"
  std::string control_tracker = "ekf";  // the estimate the skills act on (the paper's agent used its EKF)
  bool keep_log = false;          // build the per-cycle CSV log
  std::vector<int> runs_to_log;   // run indices (seed-major, as `runs` below) recorded for a monitor log
};

// Error sums of one tracker over cycles.
struct ErrorSums {
  double abs_x = 0, abs_y = 0, sq = 0;  // global frame (through the agent's self-localization)
  long long n = 0;
  double in_abs_x = 0, in_abs_y = 0;    // cycles with the ball in view
  double in_sq = 0;
  long long in_n = 0;
  double ego_abs_x = 0, ego_abs_y = 0;  // torso frame, against the truth in the true torso frame
  void Add(const ErrorSums& o);
};

// Adds one cycle's error of an estimate `local` (torso frame; global through
// the agent's pose estimate `self`) against the true ball.
void ScoreEstimate(ErrorSums& e, const Frame2& self, Vec2 local, Vec2 truth, const Frame2& truth_pose, bool in_view);
inline void ScoreEstimate(ErrorSums& e, const Pose2& self, Vec2 local, Vec2 truth, const Pose2& truth_pose, bool in_view) {
  ScoreEstimate(e, Frame2(self), local, truth, Frame2(truth_pose), in_view);
}

// The errors of the landmarks an agent saw, placed with the camera pose it believed, against where
// the field has them seen from the true pose: along the line of sight (range) and across it, by
// the landmark's true distance. What the self-localisation is corrected with.
struct LandmarkErrorSums {
  static constexpr double kBinEdgesM[] = {5, 10, 15, 25};  // m, upper edges; farther: the last bin
  static constexpr int kBins = 4;
  long long n[kBins] = {};
  double abs_range[kBins] = {}, abs_cross[kBins] = {}, range[kBins] = {}, cross[kBins] = {};
  // z: the landmark placed by the agent (torso frame); truth: where it lies in the true torso frame
  void Add(Vec2 z, Vec2 truth);
  void Add(const LandmarkErrorSums& o);
};

// What the robot's body does in a cycle, for the split of the errors: walking (or standing), a
// kick or a get-up running, lying.
enum class Activity : std::uint8_t { kWalking = 0, kSkill = 1, kLying = 2 };
inline constexpr int kActivities = 3;
Activity ActivityOf(bool fallen, bool motion_busy);
const char* ActivityName(Activity a);

// A run's scored cycles of one activity: the self-localisation's and every tracker's errors.
struct ActivitySums {
  long long cycles = 0;
  double self_abs_x = 0, self_abs_y = 0, self_abs_theta = 0;  // m, m, rad
  std::vector<ErrorSums> errors;                               // per tracker
  void Add(const ActivitySums& o);
};

struct TrackerSummary {
  std::string name;
  long long cycles = 0, inview_cycles = 0;  // scored; 0: the errors below mean nothing (null in summary.json)
  double mae_x_m = 0, mae_y_m = 0, rmse_m = 0;
  double inview_mae_x_m = 0, inview_mae_y_m = 0;
  double outview_mae_x_m = 0, outview_mae_y_m = 0;  // the cycles without the ball in view
  double inview_fraction = 0;                      // of the scored cycles
  double outview_sq_share = 0;                     // of the squared error, from the cycles out of view
  double ego_mae_x_m = 0, ego_mae_y_m = 0;
  long long divergence_resets = 0, jump_resets = 0, rejected = 0;
};

// One tracker's summary from its pooled error sums (the resets stay 0).
TrackerSummary SummarizeErrors(const std::string& name, const ErrorSums& e);

// The ball and the estimates over time, for the figures (first run only).
struct Series {
  std::vector<double> t, true_x, true_y;
  std::vector<std::vector<double>> est_x, est_y;  // per tracker
};

struct RunOutcome {
  double sim_seconds = 0;
  long long cycles = 0;
  bool goal = false;
  long long kicks = 0, falls = 0, frames = 0, frames_with_ball = 0, heard_used = 0;
  double self_loc_abs_x = 0, self_loc_abs_y = 0;  // sums over cycles
  LandmarkErrorSums landmarks;         // every frame the localiser may take, scored or not
  std::array<ActivitySums, kActivities> by_activity;  // the scored cycles, split by Activity
  std::vector<ErrorSums> errors;       // per tracker
  std::vector<long long> resets, jumps, rejected;
  std::string log_csv;                 // rows without header, if kept
  Series series;                       // filled for run 0
};

struct TrackResult {
  TrackOptions options;
  std::vector<std::string> trackers;
  std::vector<RunOutcome> runs;        // seed-major: runs of seed 0, then of seed 1, ...
  std::vector<TrackerSummary> summary; // pooled over every run
  std::vector<std::vector<TrackerSummary>> seed_summaries;  // per root seed, per tracker: the spread's source
  double sim_seconds = 0;
  double wall_seconds = 0;
  std::string replayed_from;           // set by replay
  std::vector<EpisodeRecording> recordings;  // options.runs_to_log, in order
};

// The environment's setup from a configuration (RunTrackExperiment plays its
// runs on env::SoccerEpisode: run r of seed s is run r of the game of root seed s).
env::SoccerSetup MakeSoccerSetup(const Config& c);

// Column header of the `--log` CSV.
std::string TrackLogHeader(const std::vector<std::string>& trackers);

// Scores one cycle: every tracker's estimate `est_m` (torso frame, placed with the agent's pose
// belief `self`) against the true ball, and the belief against the true pose, overall and for the
// cycle's activity (none: the overall sums only, as for a log without the body's columns). Sizes
// the run's sums on its first call.
void ScoreCycle(RunOutcome& out, std::optional<Activity> activity, const Pose2& self, const std::vector<Vec2>& est_m, Vec2 ball,
                const Pose2& truth_pose, bool in_view);

Result<TrackResult> RunTrackExperiment(const Config& config, const TrackOptions& options);
// Runs the trackers offline on a `--log` file's text; errors as in the live run.
Result<TrackResult> ReplayTrackLog(const Config& config, const std::string& log_text, const std::string& name);

// Fills result.summary from the runs.
void Summarize(TrackResult& result);

}  // namespace ka::exp
