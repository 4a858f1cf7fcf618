// `keepaway3d learn`: the paper's Figure 5. Independent learning runs, one
// per (ball tracker, seed index), each with one SMDP learner per keeper
// (paper IV-B: "each keeper learns the keep-away behavior individually"),
// play keepaway episodes until `hours` of simulated play; the learning
// curve is a moving average of episode duration against simulated hours.
//
// Streams: run (tracker, s) plays the episodes of root seed RunSeed(seed, s)
// (the baselines' episode derivation, so run s under naive and under EKF
// meet the same starts and noise: paired), and keeper k explores with the
// stream Rng(seed).Split(kStreamExplore).Split(s).Split(k). Runs are
// independent jobs, so the thread count changes no bit; the whole learning
// state is checkpointed at episode boundaries and a resumed run continues
// to the same bits as one never interrupted.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/params.h"
#include "core/rng.h"
#include "core/status.h"
#include "exp/baselines.h"
#include "exp/config.h"
#include "exp/learn_params.h"
#include "exp/stats.h"
#include "rl/sarsa.h"
#include "rl/tile_coder.h"

namespace ka::exp {

struct LearnOptions {
  double hours = 10;                  // simulated hours of play per run
  int seeds = 2;                      // independent learners per tracker
  std::uint64_t seed = 1;             // root seed
  int threads = 1;
  std::vector<std::string> trackers = {"naive", "ekf"};
  std::string taker_tracker = "ekf";  // the taker's ball tracker, as in the baselines
  std::string learner = "sarsa";      // rl::MakeLearner kind: sarsa or true-online-sarsa
  int baseline_episodes = 100;        // episodes per cell of the reference levels (0: none)
  std::string checkpoint_path;        // empty: no checkpoint
  double checkpoint_every_s = 2.0;    // wall seconds between checkpoint writes (at most)
  std::string resume_path;            // empty: a fresh run
  std::vector<std::string> overrides; // the configuration overrides: kept in the checkpoint, they must match on resume
  // testing: every run stops after this many episodes in this call (-1: no limit)
  long long stop_after_episodes = -1;
  // progress: fraction of the simulated hours done, in [0, 1]
  std::function<void(double)> progress;
};

// One episode of a run, for the curve and the raw data.
struct EpisodePoint {
  double end_h = 0;       // simulated training hours at the episode's end
  double duration_s = 0;  // episode length
  int reason = 0;         // keepaway::EndReason
  int decisions = 0, passes = 0;
};

// One learning run: the keepers' learners for one tracker and one seed.
class LearnRun {
 public:
  static Result<std::unique_ptr<LearnRun>> Create(const Config& c, const LearnOptions& o, const std::string& tracker,
                                                  int seed_index);
  // Plays one episode with learning on.
  Status PlayEpisode();
  bool done() const { return sim_s_ >= target_s_; }
  // The whole state (learners, exploration streams, history) as a sealed checkpoint blob.
  std::string Encode() const;
  // Continues from Encode()'s bytes; `name` starts every error.
  Status Restore(std::string_view bytes, std::string_view name);

  const std::string& tracker() const { return tracker_; }
  int seed_index() const { return seed_index_; }
  std::uint64_t run_seed() const { return run_seed_; }
  double sim_seconds() const { return sim_s_; }
  long long episodes() const { return static_cast<long long>(history_.size()); }
  const std::vector<EpisodePoint>& history() const { return history_; }
  std::vector<rl::TileCodedLearner*> learners() const;

 private:
  LearnRun(const Config& c, const LearnOptions& o) : c_(&c), o_(&o) {}
  const Config* c_;
  const LearnOptions* o_;
  std::string tracker_;
  int seed_index_ = 0;
  std::uint64_t run_seed_ = 0;
  double target_s_ = 0, sim_s_ = 0;
  std::vector<std::unique_ptr<rl::TileCodedLearner>> learners_;
  std::vector<Rng> explore_;
  std::vector<EpisodePoint> history_;
};

// What a checkpoint was written with: enough to resume it with no other option.
struct LearnCheckpointHeader {
  double hours = 0;
  int seeds = 0;
  std::uint64_t seed = 0;
  std::string learner, taker_tracker;
  std::vector<std::string> trackers, overrides;
};
Result<LearnCheckpointHeader> ReadLearnCheckpointHeader(const std::string& path);

// The root seed of run s's episodes.
std::uint64_t RunSeed(std::uint64_t seed, int seed_index);

// A curve on a grid of simulated hours: per point the mean over seeds of
// the moving average and the band (lowest and highest seed).
struct Curve {
  std::vector<double> hours, mean_s, low_s, high_s;
};
// The moving average of one run (last `window` episodes ended by each grid point).
std::vector<double> MovingAverage(const std::vector<EpisodePoint>& h, const std::vector<double>& grid, int window);

struct TrackerCurve {
  std::string tracker;
  Curve curve;
  MeanCi final_level;             // the last `window` episodes of every seed, pooled
  Spread final_seeds;             // over the seeds' final moving averages (final_per_seed)
  std::vector<double> final_per_seed;  // each seed's final moving average
  MeanCi start_level;             // the first `window` episodes of every seed, pooled
  MeanCi greedy;                  // the final policies, learning and exploration off
};

struct LearnResult {
  LearnOptions options;
  LearnParams params;
  std::vector<std::unique_ptr<LearnRun>> runs;  // tracker-major, seeds in order
  std::vector<TrackerCurve> curves;             // options.trackers order
  bool has_baselines = false;
  BaselinesResult baselines;
  double sim_seconds = 0, wall_seconds = 0;
  bool complete = true;                         // false when stopped early (stop_after_episodes)
  const LearnRun* Find(const std::string& tracker, int seed_index) const;
  const TrackerCurve* FindCurve(const std::string& tracker) const;
};

// Runs (or resumes) every run, then the curves, the greedy evaluation and,
// unless `baselines` is given, the reference levels.
Result<LearnResult> RunLearn(const Config& c, const LearnOptions& o, const BaselinesResult* baselines = nullptr);

// Plays `episodes` episodes (root seed `seed`, episodes 0..n-1: the
// baselines' episodes) with `learners[k]` deciding greedily for keeper k,
// learning off; the learners' flags are restored afterwards and no weight changes.
// The episodes in `episodes_to_log` are recorded into `recordings` (a monitor log).
Result<MeanCi> EvaluateLearners(const Config& c, std::span<rl::TileCodedLearner* const> learners,
                                const std::string& tracker, const std::string& taker_tracker, int episodes,
                                std::uint64_t seed, const std::vector<int>& episodes_to_log = {},
                                std::vector<EpisodeRecording>* recordings = nullptr);

// Outputs: summary.json, curve and episode CSVs, figure5.png, policies/.
nlohmann::json LearnSummaryJson(const LearnResult& r, const std::vector<std::string>& overrides);
std::string FormatLearnTable(const LearnResult& r);
Status WriteLearnOutputs(const LearnResult& r, const std::vector<std::string>& overrides, const std::string& dir);
// The policy file of a run's keeper inside an output directory.
std::string PolicyFileName(const std::string& tracker, int seed_index, int keeper);

}  // namespace ka::exp
