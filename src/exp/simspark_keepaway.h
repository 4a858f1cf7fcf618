// `simspark keepaway`: the paper's Table II on the real server. Three
// keepers (left team) and one taker (right team), each its own connection
// and its own live::NaoAgent running the embedded keepaway's players
// (keepaway/agents.h) on its own perception; a trainer on the monitor port
// places the robots and the ball at each episode's start as the embedded
// task draws it (KeepawayStart, the same seed and episode index), and the
// same keepaway::Referee ends the episode from the monitor's truth.
//
// Episodes run cell by cell within an episode index (episode 0 of every
// cell, then episode 1, ...), so a run cut short has its cells balanced.
// Each finished episode is appended to a progress file; a run started
// again on the same file skips the episodes it holds.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/status.h"
#include "exp/baselines.h"
#include "exp/config.h"
#include "exp/pass_follow.h"
#include "keepaway/task.h"
#include "live/session.h"
#include "rl/sarsa.h"
#include "simspark/monitor.h"

namespace ka::exp {

// Penalties (a foul's records less its repeats, simspark::MonitorFoul) by
// whom the server called them on and its name for them (FoulKey:
// "keeper_charging", "taker_touching", ...).
using FoulCounts = std::map<std::string, long long>;
std::string FoulKey(const simspark::MonitorFoul& f);

struct SimsparkKeepawayOptions {
  live::ServerOptions server;
  int episodes = 20;                 // per cell
  std::uint64_t seed = 1;
  std::vector<std::string> behaviors = {"random", "always-hold", "hand-coded"};  // and "learned" with policies
  std::vector<std::string> trackers = {"naive", "ekf"};
  std::string taker_tracker = "ekf"; // as `baselines`
  std::string taker_team = "Takers"; // the right team's name
  int robot_type = 0;
  std::string progress_path;         // finished episodes, one JSON line each; empty: none (no resume)
};

// One finished live episode: the embedded outcome's fields, and the server's fouls.
struct LiveEpisode {
  std::string behavior, tracker;
  KeepawayEpisodeOutcome outcome;
  FoulCounts fouls;
  long long play_on_restores = 0;    // times the server's rules left PlayOn and the trainer set it back
  // what the episode cost, its pause and placement included (since the previous
  // episode's end, or the session's start): the server's time and the wall's
  double session_game_s = 0, session_wall_s = 0;
};
nlohmann::json LiveEpisodeJson(const LiveEpisode& e);
Result<LiveEpisode> LiveEpisodeFromJson(const nlohmann::json& j);

struct SimsparkKeepawayResult {
  BaselinesResult table;             // the cells in `baselines` form
  std::vector<LiveEpisode> episodes; // every finished episode, in run order (resumed ones first)
  int resumed = 0;                   // episodes taken from the progress file
  FoulCounts fouls;                  // during episodes, over all cells
  FoulCounts fouls_between;          // while the trainer placed robots
  long long says_dropped = 0;        // keepers' ball messages not sent (characters the server's parser cuts)
  long long parse_errors = 0;        // server messages the agents could not decode
  double game_seconds = 0;           // the server's simulated time in this session
  double session_wall_seconds = 0;
  // the same summed over every episode with them (resumed ones too): the pace of the whole run
  double run_game_seconds = 0, run_wall_seconds = 0;
};

// The truth the referee judges: the ball and the robots' ground points from
// the monitor (keepers: left team, unum 1..keepers; takers: right team,
// unum 1..takers). Empty when the scene lacks the ball or one of them.
struct KeepawayTruth {
  double time_s = 0;
  Vec2 ball;
  std::vector<Vec2> keepers, takers;
  std::vector<char> lying;  // keepers then takers: torso below live::kFallenTorsoHeightM
};
std::optional<KeepawayTruth> KeepawayTruthFromScene(const simspark::MonitorScene& scene, int keepers, int takers);

// keepaway::Referee fed from monitor frames: each new game time of the
// scene is one judgement; fouls the scene reports after Reset are counted.
// The same frames go to the pass judge (passes()), which the live loop
// tells of the keepers' pass decisions and kick motions, and to the
// contact meter (robots touching and falling).
class MonitorReferee {
 public:
  explicit MonitorReferee(const keepaway::KeepawayParams& p) : p_(p), referee_(p), passes_(p), contact_(p.contact) {}
  void Reset(const simspark::MonitorScene& scene);
  // Judges the scene if its clock advanced; the end reason so far.
  keepaway::EndReason Update(const simspark::MonitorScene& scene);
  const keepaway::Referee& referee() const { return referee_; }
  const FoulCounts& fouls() const { return fouls_; }
  long long judged() const { return judged_; }
  LivePassJudge& passes() { return passes_; }
  const LivePassJudge& passes() const { return passes_; }
  const keepaway::ContactMeter& contact() const { return contact_; }

 private:
  keepaway::KeepawayParams p_;
  keepaway::Referee referee_;
  LivePassJudge passes_;
  keepaway::ContactMeter contact_;
  double last_time_s_ = -1;
  std::size_t fouls_seen_ = 0;
  FoulCounts fouls_;
  long long judged_ = 0;
};

// The trainer's commands for an episode start: every robot moved upright
// to its start pose (`torso_z_m` high), the ball at rest on the ground,
// play on.
Result<std::vector<std::string>> KeepawayPlacementCommands(const keepaway::EpisodeStart& start, double torso_z_m,
                                                           double ball_radius_m);

// The policies a behaviour plays: the baselines by name, "learned" the
// loaded policies (one for all keepers or one each) greedily.
struct KeeperPolicySource {
  std::vector<std::string> files;  // as given
  std::vector<std::unique_ptr<rl::TileCodedLearner>> learned;  // one per keeper
  Result<std::vector<std::unique_ptr<keepaway::KeeperPolicy>>> Make(const std::string& behavior, int keepers,
                                                                   int takers) const;
};
// Loads --policy files and checks them against the keepaway state layout.
Result<KeeperPolicySource> LoadKeeperPolicies(const std::vector<std::string>& files, int keepers, int takers);

// Runs the live episodes; `progress` (may be null) sees each finished one.
Result<SimsparkKeepawayResult> RunSimsparkKeepaway(const Config& config, const SimsparkKeepawayOptions& opt,
                                                   const KeeperPolicySource& policies,
                                                   const std::function<void(const LiveEpisode&, int done, int total)>& progress);

// summary.json in `baselines` form plus `fouls`, `server`, the speed and,
// when given, the embedded simulator's table for the same cells.
Status WriteSimsparkKeepawayOutputs(const SimsparkKeepawayResult& r, const SimsparkKeepawayOptions& opt,
                                    const BaselinesResult* embedded, const std::vector<std::string>& overrides,
                                    const std::string& dir);
std::string FormatSimsparkKeepawayTable(const SimsparkKeepawayResult& r, const BaselinesResult* embedded);

}  // namespace ka::exp
