// `keepaway3d baselines`: the paper's Table II. Each behaviour (random,
// always-hold, hand-coded) plays `episodes` episodes of keepaway under each
// ball localization (naive, EKF); episode i of every cell has the same start
// and noise streams (common random numbers), so naive and EKF are paired.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/status.h"
#include "exp/config.h"
#include "exp/keepaway_episode.h"
#include "exp/stats.h"

namespace ka::exp {

struct BaselinesOptions {
  int episodes = 500;            // per cell
  std::uint64_t seed = 1;
  int threads = 1;
  std::vector<std::string> behaviors = {"random", "always-hold", "hand-coded"};
  std::vector<std::string> trackers = {"naive", "ekf"};
  std::string taker_tracker = "ekf";  // the taker's ball tracker, the same in every cell, ours
  std::vector<int> episodes_to_log;   // episode indices recorded in every cell, for a monitor log (none: no recording)
};

// What the passes of a cell did.
struct PassSummary {
  long long kicks = 0;             // kicks by keepers that met the ball
  long long received = 0, to_intended = 0, intercepted = 0, out = 0, stopped = 0, ended = 0;
  double mean_skill_s = 0;         // decision to pass until the foot meets the ball
  double mean_speed_mps = 0;       // ball speed after the kick
  double mean_distance_m = 0;      // ball travel per pass
  double success_rate = 0;         // received by a keeper / kicks
};

struct CellResult {
  std::string behavior, tracker;
  std::vector<KeepawayEpisodeOutcome> episodes;
  MeanCi duration;                 // episode length, s
  long long ended_out = 0, ended_taken = 0, ended_time = 0;
  long long decisions = 0, pass_decisions = 0, kick_misses = 0, falls = 0;
  double keeper_ball_error_m = 0;  // mean over episodes of the keepers' mean ball-belief error
  double keeper_ball_unseen = 0;   // mean over episodes of the fraction of keeper cycles without a fresh sighting
  long long heard_ball_cycles = 0; // player cycles acting on a ball heard from a teammate, over the cell's episodes
  PassSummary passes;
  keepaway::ContactCounts contact; // robots touching and falling, over the cell's episodes
};

struct BaselinesResult {
  BaselinesOptions options;
  int keepers = 3, takers = 1;
  std::vector<CellResult> cells;   // behaviour-major, trackers in options order
  double sim_seconds = 0;          // simulated time of every episode
  double wall_seconds = 0;
  std::vector<EpisodeRecording> recordings;  // options.episodes_to_log of every cell, cell-major
  const CellResult* Find(const std::string& behavior, const std::string& tracker) const;
};

// The paper's Table II (episode seconds).
struct PaperTable2 {
  std::string behavior;
  double naive_s, ekf_s, improvement_pct;
};
const std::vector<PaperTable2>& PaperTable2Rows();

Result<BaselinesResult> RunBaselines(const Config& config, const BaselinesOptions& options);
// Fills the summaries of a cell from its episodes.
void SummarizeCell(CellResult& cell);
double ImprovementPct(double naive_s, double ekf_s);
// The EKF cell's change over the naive cell, paired episode by episode
// (both cells play the same episode starts), with its 95 % CI.
PairedChange PairedImprovement(const CellResult& naive, const CellResult& other);

// A cell's or an episode's contact counts (keepaway/contact.h), with their rates;
// ContactFromJson reads the counts back (absent: zero, as in files before them).
nlohmann::json ContactJson(const keepaway::ContactCounts& c);
keepaway::ContactCounts ContactFromJson(const nlohmann::json& j);

nlohmann::json BaselinesSummaryJson(const BaselinesResult& r, const std::vector<std::string>& overrides);
// The printed table: ours beside the paper's, end reasons, passes, speed.
std::string FormatBaselinesTable(const BaselinesResult& r);
// summary.json, one episode log per cell, the duration histogram (CSV + PNG) into `dir`.
Status WriteBaselinesOutputs(const BaselinesResult& r, const std::vector<std::string>& overrides,
                             const std::string& dir);

}  // namespace ka::exp
