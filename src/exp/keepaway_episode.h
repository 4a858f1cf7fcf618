// One keepaway episode on the embedded simulator: the world, one world
// model and one agent per player, the referee judging the true state. The
// keepers' ball estimate comes from `tracker` (the paper's naive or EKF
// localization); everything an agent does goes through its percepts.
//
// Common random numbers: the start, the simulator's seed and the policies'
// exploration stream derive from (seed, episode) alone, so the same episode
// index gives the same start and noise streams whatever the tracker, the
// behaviour or the thread count.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/status.h"
#include "exp/config.h"
#include "exp/monitor_recording.h"
#include "keepaway/decisions.h"
#include "keepaway/policy.h"
#include "keepaway/task.h"

namespace ka::exp {

struct KeepawayEpisodeSpec {
  int episode = 0;                     // index within the run
  std::uint64_t seed = 1;              // root seed of the run
  std::string tracker = "ekf";         // the keepers' ball tracker
  std::string taker_tracker = "ekf";   // the takers' (the same in every cell, ours)
};

// What became of one kick by a keeper, judged on the true state.
struct PassRecord {
  int passer = 0;               // keeper index
  int intended = -1;            // keeper index the passer aimed at
  double skill_s = 0;           // from the decision to pass to the foot meeting the ball
  double speed_mps = 0;         // ball speed just after the kick
  double distance_m = 0;        // ball travel until the pass ended
  std::string outcome;          // "received" (by a keeper), "intercepted" (a taker), "out", "stopped", "ended"
  bool to_intended = false;     // received by the keeper it was aimed at
};

struct KeepawayEpisodeOutcome {
  int episode = 0;
  double start_s = 0, end_s = 0, duration_s = 0;
  keepaway::EndReason reason = keepaway::EndReason::kNone;
  long long cycles = 0;
  long long decisions = 0, hold_decisions = 0, pass_decisions = 0;
  long long kicks = 0, kick_misses = 0, falls = 0;
  double keeper_ball_error_m = 0;   // mean over keeper cycles of |believed - true ball| (keepers with an estimate)
  double keeper_ball_unseen = 0;    // fraction of keeper cycles with the ball unseen for more than one camera period
  long long heard_ball_cycles = 0;  // player cycles (keepers and takers) whose ball belief came from a teammate's message
  std::vector<PassRecord> passes;
};

// The streams of an episode (fixed numbers, see docs/keepaway.md).
keepaway::EpisodeStart KeepawayStart(const Config& c, std::uint64_t seed, int episode);
// The keepers' exploration stream of an episode (KeeperDecisions splits it per keeper).
Rng KeepawayPolicyStream(std::uint64_t seed, int episode);

// Runs one episode with `policies[k]` deciding for keeper k; `observer` (may
// be null) sees every decision and the end; `recording` (may be null) is
// given every cycle, for a monitor log (it changes nothing).
Result<KeepawayEpisodeOutcome> RunKeepawayEpisode(const Config& c, const KeepawayEpisodeSpec& spec,
                                                  std::span<keepaway::KeeperPolicy* const> policies,
                                                  keepaway::EpisodeObserver* observer = nullptr,
                                                  EpisodeRecording* recording = nullptr);


}  // namespace ka::exp
