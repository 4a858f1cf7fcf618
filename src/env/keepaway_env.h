// Keepaway as a steppable environment: an immutable game and a copyable
// episode (OpenSpiel's split of a game and its states).
//
// A KeepawayEpisode is the whole world of one episode on the embedded
// simulator: the simulator, one world model and one agent per player, the
// referee judging the true state and the pass statistics. It plays the
// cycles itself and stops where a keeper in possession must decide; the
// caller then gives that decision's action (Act) and the episode plays on to
// the next decision or the end. What the deciding keeper reports is its own
// state variables (keepaway/state.h, from its world model: never the true
// state), and the SMDP reward is the simulated time since that keeper's
// previous decision (the paper, Section IV-B).
//
// Common random numbers: the start, the simulator's seed and the keepers'
// exploration stream derive from (seed, episode) alone, so the same episode
// index gives the same start and noise streams whatever the tracker, the
// behaviour or the thread count. One (game, episode) gives the same episode
// bit for bit, and a copy of an episode goes on exactly as the original
// does when given the same actions.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "agent/world_model.h"
#include "core/rng.h"
#include "core/status.h"
#include "env/pass_follow.h"
#include "env/pass_record.h"
#include "keepaway/agents.h"
#include "keepaway/contact.h"
#include "keepaway/task.h"
#include "sim/simulator.h"
#include "track/params.h"

namespace ka::env {

// What a keepaway game is made of (exp builds it from its Config).
struct KeepawaySetup {
  sim::SimParams sim;
  keepaway::KeepawayParams keepaway;
  agent::SkillParams skill;
  track::TrackParams track;
  agent::WorldModel::Config world_model;
};

// A player whose last sighting of the ball is older than this has it unseen: more than one
// camera period (60 ms, every third 20 ms cycle) without a sighting. The keepers' unseen
// share (both worlds) and the replays' "seen" use it.
inline constexpr double kBallUnseenS = 0.07;  // s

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
  keepaway::ContactCounts contact;  // robots touching and falling, on the truth (evaluation only)
};

// The streams of an episode (fixed numbers, see docs/keepaway.md).
keepaway::EpisodeStart KeepawayStart(const keepaway::KeepawayParams& p, std::uint64_t seed, int episode);
// The keepers' exploration stream of an episode (KeeperDecisions splits it per keeper).
Rng KeepawayPolicyStream(std::uint64_t seed, int episode);
// The simulator's seed of an episode.
std::uint64_t KeepawayWorldSeed(std::uint64_t seed, int episode);

// The game: the setup, the team sizes, the trackers and the root seed. Immutable
// (a cheap handle: copies share one setup).
class KeepawayGame {
 public:
  // Checks the setup and the tracker names; an error names what is wrong.
  static Result<KeepawayGame> Create(const KeepawaySetup& setup, std::uint64_t seed, const std::string& tracker = "ekf",
                                     const std::string& taker_tracker = "ekf");

  const KeepawaySetup& setup() const { return *setup_; }
  int keepers() const { return setup_->keepaway.keepers; }
  int takers() const { return setup_->keepaway.takers; }
  int num_actions() const;     // 0 hold, a >= 1 pass to the a-th nearest teammate
  int num_state_vars() const;  // keepaway/state.h's N vs M vector
  std::uint64_t seed() const { return seed_; }
  const std::string& tracker() const { return tracker_; }
  const std::string& taker_tracker() const { return taker_tracker_; }

 private:
  KeepawayGame() = default;
  std::shared_ptr<const KeepawaySetup> setup_;
  std::uint64_t seed_ = 1;
  std::string tracker_, taker_tracker_;
};

// The decision a keeper must take now.
struct KeeperDecision {
  int keeper = 0;              // 0-based keeper index (uniform number - 1)
  double time_s = 0;           // simulated time
  std::vector<double> state;   // its state variables (keepaway/state.h), from its own world model
  double reward_s = 0;         // the SMDP reward: time since its previous decision (0 for its first)
  bool first = false;          // its first decision of the episode
};

class KeepawayEpisode;

// Sees an episode as it plays (a monitor log, statistics); changes nothing.
class EpisodeListener {
 public:
  virtual ~EpisodeListener() = default;
  // Keeper `keeper` took `action` (called by Act before the cycle goes on).
  virtual void OnAction(const KeepawayEpisode& /*e*/, int /*keeper*/, int /*action*/) {}
  // Every player has acted in this cycle; the simulator steps next.
  virtual void OnCycle(const KeepawayEpisode& /*e*/) {}
};

class KeepawayEpisode {
 public:
  // Episode `episode` of `game`, played up to its first decision (or its end).
  static Result<KeepawayEpisode> Create(const KeepawayGame& game, int episode, EpisodeListener* listener = nullptr);

  // Copies go on independently (a copy shares the listener: set_listener
  // gives it another or none).
  KeepawayEpisode(const KeepawayEpisode&) = default;
  KeepawayEpisode& operator=(const KeepawayEpisode&) = default;
  KeepawayEpisode(KeepawayEpisode&&) noexcept = default;
  KeepawayEpisode& operator=(KeepawayEpisode&&) noexcept = default;
  void set_listener(EpisodeListener* l) { listener_ = l; }

  // The episode has ended (no decision pending).
  bool done() const { return ended_; }
  // The pending decision; only while !done().
  const KeeperDecision& decision() const { return decision_; }
  // Takes the pending decision's action and plays on to the next decision or
  // the end. An action outside [0, num_actions) or one after the end is refused.
  Status Act(int action);

  // After the end: per keeper the time from its last decision to the end
  // (0 for a keeper that never decided), and whether it decided at all.
  const std::vector<double>& terminal_reward_s() const { return terminal_s_; }
  const std::vector<bool>& decided() const { return decided_; }
  // What the episode was, complete once done() (the counts so far before).
  const KeepawayEpisodeOutcome& outcome() const { return out_; }
  keepaway::EndReason reason() const { return out_.reason; }

  const KeepawayGame& game() const { return game_; }
  int episode() const { return out_.episode; }
  double time_s() const { return sim_.truth().time_s; }
  // For listeners and evaluation only (the agents never see the truth).
  const sim::WorldTruth& truth() const { return sim_.truth(); }
  const agent::WorldModel& world_model(int player) const { return wms_[static_cast<std::size_t>(player)]; }
  const keepaway::KeeperAgent& keeper(int k) const { return keepers_[static_cast<std::size_t>(k)]; }
  int num_players() const { return static_cast<int>(wms_.size()); }

 private:
  KeepawayEpisode(const KeepawayGame& game, int episode);
  // Plays until a keeper must decide or the episode ends.
  void Run();
  // Player `player_` sends its command; the cycle goes on with the next player.
  void EndPlayer(const sim::Command& cmd);
  // After every player acted: the step, the true state's judgement.
  void EndCycle();
  void EndEpisode();


  KeepawayGame game_;
  EpisodeListener* listener_ = nullptr;
  sim::Simulator sim_;
  std::vector<agent::WorldModel> wms_;
  std::vector<keepaway::KeeperAgent> keepers_;
  std::vector<keepaway::TakerAgent> takers_;
  keepaway::Referee referee_;
  std::vector<sim::Percepts> per_;
  std::vector<Vec2> true_keepers_, true_takers_;
  int player_ = 0;              // the player acting next in this cycle
  bool ended_ = false;
  KeeperDecision decision_;
  std::vector<double> last_decision_s_, pass_decision_s_, terminal_s_;
  std::vector<bool> decided_;
  PassFollower pass_;   // each keeper's kick, followed on the true state
  keepaway::ContactMeter contact_;  // robots touching and falling, on the true state
  std::vector<Vec2> robots_at_;     // every robot's true ground point (keepers, then takers)
  std::vector<char> robots_lying_;
  long long last_kicks_ = 0;
  double err_sum_ = 0;
  long long err_n_ = 0, unseen_n_ = 0;
  KeepawayEpisodeOutcome out_;
};

}  // namespace ka::env
