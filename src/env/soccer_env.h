// The soccer scenario of Table I as a steppable environment: an immutable
// game and a copyable episode, as env/keepaway_env.h splits keepaway.
//
// A SoccerEpisode is the whole world of one `track` run on the embedded
// simulator: the simulator, one agent and its world model with every
// tracker (track::TrackerNames()) fed the identical percept stream, and the
// referee. Step() plays one 20 ms cycle: the trainer's ball (standing), the
// agent's percepts, the world model's update, the agent's command, the
// simulator's step and the referee (a goal ends the run, a ball out of the
// field is put back in). After it the episode shows what that cycle was:
// the percepts, every tracker's estimate, the truth they are scored against,
// whether the ball was in view and whether the cycle is scored.
//
// Scenarios: "soccer", the paper's default behaviour (walk to the ball,
// kick towards the goal) until a goal or soccer.max_time_s; "standing", the
// real-server measurement's robot that stands and watches the balls a
// trainer rolls past it, for standing.duration_s.
//
// Run r of root seed s draws its start and trainer balls from stream 11 and
// seeds the simulator from stream 12 of Rng(s).Split(r) (docs/design.md), so
// one (game, run) gives the same run bit for bit whatever the thread count,
// and a copy of an episode goes on exactly as the original does.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "agent/skills.h"
#include "agent/soccer_agent.h"
#include "agent/world_model.h"
#include "core/rng.h"
#include "core/status.h"
#include "env/scenarios.h"
#include "sim/simulator.h"
#include "track/params.h"

namespace ka::env {

// What a soccer game is made of (exp builds it from its Config).
struct SoccerSetup {
  sim::SimParams sim;
  agent::SkillParams skill;
  track::TrackParams track;
  agent::WorldModel::Config world_model;  // the agent's knowledge; `localize` is the scenario's (below)
  SoccerScenarioParams soccer;
  StandingScenarioParams standing;
};

enum class SoccerScenario { kSoccer, kStanding };
// "soccer", "standing"; an unknown name is an error.
Result<SoccerScenario> ParseSoccerScenario(const std::string& name);
const char* SoccerScenarioName(SoccerScenario s);

// How a run ended.
enum class SoccerEnd { kNone, kGoal, kTime };
const char* SoccerEndName(SoccerEnd e);  // "none", "goal", "time"

// The game: the setup, the scenario, the trackers (every one, one of them
// the control tracker the skills act on) and the root seed. Immutable (a
// cheap handle: copies share one setup).
class SoccerGame {
 public:
  // Checks the setup's scenario parameters and the control tracker; an error names what is wrong.
  static Result<SoccerGame> Create(const SoccerSetup& setup, SoccerScenario scenario, std::uint64_t seed,
                                   const std::string& control_tracker = "ekf");

  const SoccerSetup& setup() const { return *setup_; }
  SoccerScenario scenario() const { return scenario_; }
  std::uint64_t seed() const { return seed_; }
  const std::vector<std::string>& trackers() const { return trackers_; }
  int control() const { return control_; }  // index into trackers()
  // A run without a goal ends here (the scenario's length).
  double max_time_s() const;

 private:
  SoccerGame() = default;
  std::shared_ptr<const SoccerSetup> setup_;
  SoccerScenario scenario_ = SoccerScenario::kSoccer;
  std::uint64_t seed_ = 1;
  std::vector<std::string> trackers_;
  int control_ = 0;
};

class SoccerEpisode;

// Sees an episode as it plays (a monitor log); changes nothing.
class SoccerListener {
 public:
  virtual ~SoccerListener() = default;
  // The agent has acted in this cycle; the simulator steps next (truth() is the cycle's).
  virtual void OnCycle(const SoccerEpisode& /*e*/) {}
};

class SoccerEpisode {
 public:
  // Run `run` of `game`, before its first cycle.
  static Result<SoccerEpisode> Create(const SoccerGame& game, int run, SoccerListener* listener = nullptr);

  // Copies go on independently (a copy shares the listener: set_listener
  // gives it another or none).
  SoccerEpisode(const SoccerEpisode&) = default;
  SoccerEpisode& operator=(const SoccerEpisode&) = default;
  SoccerEpisode(SoccerEpisode&&) noexcept = default;
  SoccerEpisode& operator=(SoccerEpisode&&) noexcept = default;
  void set_listener(SoccerListener* l) { listener_ = l; }

  // Plays one cycle; a step after the end is refused.
  Status Step();
  bool done() const { return end_ != SoccerEnd::kNone; }
  SoccerEnd end() const { return end_; }

  // The last cycle played (nothing before the first Step):
  // what the agent perceived,
  const sim::Percepts& percepts() const { return per_; }
  // what it believes after taking it in (every tracker, local and global; its self-localization),
  const agent::WorldModel& world_model() const { return wm_; }
  // the truth when it sensed, for scoring only (the agent never sees it),
  Vec3 true_ball() const { return true_ball_; }
  const Pose2& true_pose() const { return true_pose_; }
  // the ball in the latest camera frame, at most one frame period old,
  bool in_view() const { return in_view_; }
  // and whether the cycle counts: from the first measurement on, not just after a trainer's placement.
  bool scored() const { return scored_; }

  const SoccerGame& game() const { return game_; }
  int run() const { return run_; }
  long long cycles() const { return cycles_; }  // cycles played
  double time_s() const { return sim_.truth().time_s; }
  // The world now (after the last step); for listeners and evaluation only.
  const sim::WorldTruth& truth() const { return sim_.truth(); }
  const agent::SoccerAgent& agent() const { return agent_; }

 private:
  SoccerEpisode(const SoccerGame& game, int run, std::vector<std::unique_ptr<track::BallTracker>> trackers);

  SoccerGame game_;
  SoccerListener* listener_ = nullptr;
  int run_ = 0;
  Rng scen_;                 // the scenario's draws: the start, then the trainer's balls
  sim::Simulator sim_;
  agent::WorldModel wm_;
  agent::SoccerAgent agent_;
  Pose2 start_;              // the commanded start (the standing robot's balls are placed around it)
  sim::Percepts per_;
  Vec3 true_ball_;
  Pose2 true_pose_;
  bool in_view_ = false, scored_ = false;
  bool scoring_ = false;     // a measurement has come
  bool placed_ = false;      // a trainer's ball not yet seen by a camera frame
  std::int64_t last_frame_cycle_ = 0;
  double next_ball_s_ = 0, placed_at_s_ = -1e9;
  long long cycles_ = 0;
  SoccerEnd end_ = SoccerEnd::kNone;
};

}  // namespace ka::env
