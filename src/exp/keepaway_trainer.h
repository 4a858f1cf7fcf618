// The trainer of `simspark keepaway`: the state machine that runs the live
// episodes one after another on the monitor port (docs/keepaway-live.md,
// "The trainer and the referee").
//
//   pause   the agents stand (live::TrainerPause), the game clock goes
//           back to 0 (`(time 0)`) until the agents' and the monitor's
//           clocks show it;
//   settle  the placement commands of the next episode's start are sent;
//           once the monitor shows the ball and every robot within
//           placed_m of their places (at most settle_max_s later) the
//           referee starts and the agents go;
//   play    MonitorReferee judges each new monitor time until the episode
//           ends (then the next pause); a play mode other than PlayOn (a
//           foul's free kick) is set back to PlayOn; a monitor clock that
//           stands still for stall_s of wall time is an error;
//   done    every episode played.
//
// It reads only what it is given each cycle (TrainerClocks and the monitor
// scene) and acts only through KeepawayTrainerHost, so it runs as well on
// fed frames as on a live session.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/status.h"
#include "exp/simspark_keepaway.h"
#include "keepaway/task.h"
#include "live/session.h"
#include "simspark/monitor.h"
#include "simspark/perceptors.h"

namespace ka::exp {

struct KeepawayTrainerParams {
  double settle_max_s = 2.0;     // s of agent time after the placement the referee starts at the latest, ours
  double placed_m = 0.3;         // m, the ball and every robot this near their places: placed, ours
  double play_on_retry_s = 0.2;  // s of game time between two PlayOn commands while the server's rules stop play, ours
  double stall_s = 10.0;         // s of wall time the monitor's game clock may stand still during play (--timeout)
  double torso_z_m = 0.405;      // m, robots are moved upright this high (standing height and 2 cm)
  double ball_radius_m = 0.042;  // m, the ball is put at rest this high
};

// What the trainer reads of the session each cycle.
struct TrainerClocks {
  double agent_s = 0;  // the first agent's clock (the server's `now`)
  double game_s = 0;   // its game clock
  std::optional<simspark::ServerPlayMode> play_mode;  // the play mode of its last message; none: not heard
  bool busy = false;   // a robot's kick or get-up runs
  double wall_s = 0;   // a steady wall clock
};

// What the trainer does to the session.
class KeepawayTrainerHost {
 public:
  virtual ~KeepawayTrainerHost() = default;
  // A trainer command on the monitor port.
  virtual Status SendMonitor(const std::string& msg) = 0;
  // Every agent stops (stands) or goes.
  virtual void PauseAgents(bool paused) = 0;
  // Episode `index` (into the trainer's starts) was placed at `start`: every agent starts afresh there.
  virtual Status EpisodePlaced(int index, const keepaway::EpisodeStart& start) = 0;
  // The referee started: the episode's counters start.
  virtual void PlayStarted() {}
  // The referee judged a new monitor time.
  virtual void Judged(const simspark::MonitorScene& scene) { (void)scene; }
  // Episode `index` ended (the referee's passes finished too); `play_on_restores`
  // PlayOn commands were sent during it.
  virtual Status EpisodeEnded(int index, const MonitorReferee& referee, long long play_on_restores) = 0;
};

enum class TrainerStage { kPause, kSettle, kPlay, kDone };

class KeepawayTrainer {
 public:
  // Plays the episodes starting at `starts`, in order; `host` is not owned.
  KeepawayTrainer(const KeepawayTrainerParams& p, const keepaway::KeepawayParams& kp,
                  std::vector<keepaway::EpisodeStart> starts, KeepawayTrainerHost* host);

  // One cycle: the first agent's clocks and the monitor's scene as they are now.
  Status Step(const TrainerClocks& c, const simspark::MonitorScene& scene);

  TrainerStage stage() const { return stage_; }
  bool done() const { return stage_ == TrainerStage::kDone; }
  // The episode placed or playing (-1 before the first placement).
  int episode() const { return current_; }
  MonitorReferee& referee() { return referee_; }
  const MonitorReferee& referee() const { return referee_; }

 private:
  Status Place(const TrainerClocks& c);
  bool Placed(const simspark::MonitorScene& scene) const;
  Status Play(const TrainerClocks& c, const simspark::MonitorScene& scene);

  KeepawayTrainerParams p_;
  keepaway::KeepawayParams kp_;
  std::vector<keepaway::EpisodeStart> starts_;
  KeepawayTrainerHost* host_;
  TrainerStage stage_ = TrainerStage::kPause;
  live::TrainerPause pause_;
  MonitorReferee referee_;
  int current_ = -1, next_ = 0;
  double stage_since_s_ = 0, last_play_on_s_ = -1e9, monitor_t_ = -1, monitor_wall_s_ = 0;
  long long restores_ = 0;
};

}  // namespace ka::exp
