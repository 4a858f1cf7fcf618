// A live session on a running rcssserver3d: agent connections (each a
// NaoAgent), an optional monitor connection with the ground truth and the
// trainer's commands, one polling loop.
//
// Every server message is recorded (flushed line by line) before it is
// used, so an error loses nothing recorded. Errors are one line naming what
// happened (no server, closed connection, malformed frame, oversized length
// prefix, timeout).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/status.h"
#include "live/nao_agent.h"
#include "live/records.h"
#include "simspark/connection.h"
#include "simspark/monitor.h"
#include "simspark/transcript.h"

namespace ka::live {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int agent_port = 3100;    // rcssserver3d's agent port (simspark-facts.md §1.1)
  int monitor_port = 3200;  // its monitor port; 0: no monitor (no ground truth)
  double timeout_s = 10.0;  // s, the server silent this long is an error
  bool sync = false;        // agent sync mode: every reply ends with (syn)
  std::string record_dir;   // transcripts in the fixtures' format; empty: none
  std::string team = "KeepAway3D";
};

// Robots the monitor saw lying (torso centre below kFallenTorsoHeightM).
inline constexpr double kFallenTorsoHeightM = 0.25;  // m; standing 0.385 (simspark-facts.md 5), lying ~0.1; ours

struct LiveAgentReport {
  int unum = 0;
  long long monitor_falls = 0;   // upright -> lying transitions in the monitor's scene
  double monitor_fallen_s = 0;   // game seconds lying
};

// Seconds on a steady clock (for wall-time limits and speed figures).
double WallNow();

// One agent connection: socket, transcripts, the agent, its start-up stage.
struct AgentLink {
  simspark::Connection conn;
  simspark::TranscriptWriter recv, sent;
  std::unique_ptr<NaoAgent> agent;
  int unum = 1;
  std::string team;      // the team it joins
  simspark::Side side = simspark::Side::kLeft;  // the side its robot plays on (for the monitor's view)
  Vec3 beam;             // x, y (own team frame), rot (deg)
  int stage = 0;         // 0: scene sent, 1: init sent, 2: beam sent, 3: running
  double first_now = -1;
  long long replies = 0;
  // the monitor's view of this robot
  bool lying = false;
  double lying_since_s = 0, lying_last_s = 0;  // game time the spell began; of the last monitor sample
  LiveAgentReport report;
};

// A live session: agents and an optional monitor, one polling loop.
class LiveSession {
 public:
  explicit LiveSession(const ServerOptions& s) : server_(s) {}

  Status OpenMonitor();

  // Connects one agent and asks the server for its robot. Call it for the
  // next agent only once the previous one is beamed (running()): robots
  // made in the same cycle appear in the same place and knock each other
  // over.
  // `team` empty: the session's team, on the left; a robot of another team
  // plays on `side` (the right, the server's second team).
  Status AddAgent(int unum, Vec3 beam, int robot_type, std::unique_ptr<NaoAgent> agent, const std::string& team = "",
                  simspark::Side side = simspark::Side::kLeft);

  // The newest agent has been beamed and has replied `cycles` times since.
  bool LastAgentSettled(long long cycles) const;

  // The trainer starts the game clock: kick-off, then play on.
  Status StartGameClock();

  Status SendMonitor(const std::string& msg);

  // Waits for and handles what the server sends next; an error when
  // nothing came within the timeout.
  Status Pump();

  // After the end: reads the monitor until its clock reaches `game_time_s`
  // (its stream lags the agents' a little) or `max_wall_s` passes.
  void CatchUpMonitor(double game_time_s, double max_wall_s);

  // Messages after this holds are left unhandled: the session is over.
  void set_done(std::function<bool()> done) { done_ = std::move(done); }
  // Called after each message of the first agent is answered: what must
  // happen at a game time (the trainer's kick-off and balls) happens at
  // that message, however many messages one read brought.
  void set_on_clock(std::function<Status()> f) { on_clock_ = std::move(f); }
  // Replaces the agents' own replies (the motion probes drive every joint themselves).
  void set_reply(std::function<std::string(const NaoAgent&)> f) { reply_ = std::move(f); }

  std::vector<std::unique_ptr<AgentLink>>& agents() { return agents_; }
  const simspark::MonitorScene& scene() const { return scene_; }
  TruthTimeline& truth() { return truth_; }
  // Starts the ground truth afresh (a new run).
  void ResetTruth() { truth_ = TruthTimeline{}; }
  long long monitor_messages() const { return monitor_messages_; }
  long long monitor_errors() const { return monitor_errors_; }
  long long full_state_requests() const { return full_state_requests_; }
  bool has_monitor() const { return monitor_.is_open(); }

  // Closes the lying spells still open at the end.
  void FinishReports();

 private:
  Status TimedOut() const;

  Status SendAgent(AgentLink& a, const std::string& msg);

  Status DrainAgent(AgentLink& a);

  Status DrainMonitor();

  // Upright or lying, for each of our robots, from the monitor's torso height.
  void WatchFalls(const std::vector<simspark::RobotTruth>& robots);

  ServerOptions server_;
  std::vector<std::unique_ptr<AgentLink>> agents_;
  simspark::Connection monitor_;
  simspark::TranscriptWriter monitor_recv_, monitor_sent_;
  simspark::MonitorScene scene_;
  TruthTimeline truth_;
  long long monitor_messages_ = 0, monitor_errors_ = 0, full_state_requests_ = 0;
  int skipped_since_request_ = 0;
  std::function<bool()> done_;
  std::function<Status()> on_clock_;
  std::function<std::string(const NaoAgent&)> reply_;
};

// Creates the record folder when there is one.
Status PrepareRecordDir(const ServerOptions& s);

// Cycles an agent runs after its beam before the next robot is made.
inline constexpr long long kSettleCyclesPerAgent = 25;  // 0.5 s: the beam acts two messages later; ours

// The trainer between two runs: the robots stand still kStopS (longer
// while a kick or a get-up ends, at most kStopMaxS: a robot that cannot get
// up is moved lying), then the game clock goes back to 0 (a half lasts
// 300 s) and the pause waits until the agents' clock and the monitor's,
// whose stream lags theirs by up to some 0.5 s of game time in sync mode,
// both show it; then the next run may be placed.
class TrainerPause {
 public:
  static constexpr double kStopS = 1.0, kStopMaxS = 4.0;  // s; ours
  static constexpr double kClockResetMaxS = 20.0;         // s of agent time for the server to set its clock back; ours
  // Starts a pause; `stand_first` false: straight to the clock reset (the first run).
  void Begin(bool stand_first) {
    stopping_ = stand_first;
    reset_sent_ = false;
    since_s_ = -1;
  }
  // One step at the first agent's time `now_s` and game time; true once
  // the next run may be placed (the pause is then over).
  Result<bool> Step(LiveSession& s, double now_s, double game_time_s, bool motion_busy);
  // The same without a session: `send` takes the trainer's command,
  // `monitor_time_s` is the monitor scene's game clock.
  Result<bool> Step(const std::function<Status(const std::string&)>& send, double monitor_time_s, double now_s,
                    double game_time_s, bool motion_busy);

 private:
  bool stopping_ = false, reset_sent_ = false;
  double since_s_ = -1;
};

// Once the newest robot stands where it was beamed, starts the game clock
// unless it runs already (a fresh server waits before kick-off); once.
Status KickOffWhenSettled(LiveSession& s, const NaoAgent& agent, bool* kicked_off);

}  // namespace ka::live
