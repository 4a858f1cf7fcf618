// One keepaway episode on the embedded simulator with a policy per keeper:
// the episode loop of env/keepaway_env.h (the world, one world model and one
// agent per player, the referee judging the true state) driven to its end,
// each decision asked of the deciding keeper's policy. The keepers' ball
// estimate comes from `tracker` (the paper's naive or EKF localization);
// everything an agent does goes through its percepts.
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
#include "env/keepaway_env.h"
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

using env::KeepawayEpisodeOutcome;
using env::PassRecord;

// The environment's setup from a configuration.
env::KeepawaySetup MakeKeepawaySetup(const Config& c);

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
