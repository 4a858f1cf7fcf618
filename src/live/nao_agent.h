// One Nao on the real server, running the same agent as the embedded
// simulator: each server message becomes the simulator's sim::Percepts
// (vision, hearing, neck angles, the torso estimate from GYR/ACC, the
// walk's odometry, fallen, a motion running), the world model and the
// behaviour (the default soccer behaviour of Table I, or standing and
// following the ball with the head) take them as they do embedded, and
// the behaviour's sim::Command goes to the motion engine, whose targets the
// joint controller turns into hinge speeds.
//
// Every message is a pure step: the same messages give the same replies, so
// a recorded session replays exactly (simspark replay).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agent/skills.h"
#include "agent/soccer_agent.h"
#include "agent/world_model.h"
#include "keepaway/agents.h"
#include "keepaway/decisions.h"
#include "keepaway/task.h"
#include "core/status.h"
#include "live/records.h"
#include "motion/body.h"
#include "motion/engine.h"
#include "motion/getup.h"
#include "motion/kick.h"
#include "simspark/perceptors.h"
#include "simspark/sexp.h"
#include "simspark/sim_percepts.h"
#include "track/tracker.h"

namespace ka::live {

enum class Behavior { kSoccer, kStand, kKeeper, kTaker };
Result<Behavior> ParseBehavior(std::string_view name);  // "soccer" | "stand" | "keeper" | "taker"
const char* BehaviorName(Behavior b);

struct NaoAgentSetup {
  Behavior behavior = Behavior::kStand;
  int robot_type = 0;
  motion::WalkParams walk;
  motion::ImuParams imu;
  motion::EngineParams engine;
  motion::FallParams fall;
  motion::GetUpParams get_up;
  motion::KickParams kick;
  simspark::PerceptOptions percepts;
  agent::WorldModel::Config world;  // `localize` is set from the behaviour: a standing robot knows its beam
  agent::SkillParams skills;
  Vec2 goal_centre{15, 0};          // m, field frame: the opponent goal the soccer behaviour kicks at
  double kick_distance_m = 5;       // m, the soccer behaviour's kick
  Pose2 start_pose;                 // field frame: the beam, the world model's start
  std::string team = "KeepAway3D";
  std::vector<std::string> tracker_names;
  int control_tracker = 0;          // index into tracker_names: the one the behaviour acts on
  keepaway::KeepawayParams keepaway;  // the keeper's and taker's task and skills
  int keepaway_index = 0;           // keeper or taker index (uniform number - 1)
};

class NaoAgent {
 public:
  // The trackers are `tracker_names`' in order, made by the caller.
  static Result<std::unique_ptr<NaoAgent>> Make(const NaoAgentSetup& setup,
                                                std::vector<std::unique_ptr<track::BallTracker>> trackers);

  // Takes one server message and decides this cycle's reply. A message
  // that does not decode is counted and returns its error; the state is
  // unchanged and the next reply repeats the last one's motion.
  Status OnMessage(std::string_view message);
  // A new run from `start` (field frame), as after a beam: the world model
  // and the behaviour start afresh (the trackers empty, scoring from the
  // next sighting), and the motion restarts from standing (the robot was
  // just put there upright: MotionEngine::Restart).
  void StartRun(const Pose2& start);
  // Paused, the soccer behaviour is not asked: the body stands where it is
  // (a kick or a get-up that runs ends first), the head still. For the
  // trainer's placements between runs.
  void set_paused(bool paused) { paused_ = paused; }
  // A keeper decides through `d` (not owned; null: the keeper does nothing).
  void set_decisions(keepaway::KeeperDecisions* d) { decisions_ = d; }
  // The behaviour acts on tracker `k` (an index into tracker_names) from now on.
  void set_control_tracker(int k) { wm_.set_control(k); }
  // The keeper behaviour's player (null for other behaviours).
  const keepaway::KeeperAgent* keeper() const { return keeper_ ? &*keeper_ : nullptr; }
  // The effectors for the last message (hinge speeds, say); without (syn).
  const std::string& Reply() const { return reply_; }

  const NaoAgentSetup& setup() const { return setup_; }
  // Own team name, for the teammate flags of players and hear.
  void set_team(std::string team) { setup_.team = std::move(team); }
  const std::vector<std::string>& tracker_names() const { return setup_.tracker_names; }
  const SessionCounts& counts() const { return counts_; }
  const std::vector<CycleRecord>& cycles() const { return cycles_; }
  const simspark::AgentMessage& last() const { return msg_; }
  const sim::Percepts& percepts() const { return percepts_; }
  const sim::Command& command() const { return cmd_; }  // the behaviour's, this cycle
  const agent::WorldModel& world() const { return wm_; }
  motion::MotionEngine& motion() { return engine_; }
  const motion::MotionEngine& motion() const { return engine_; }
  simspark::Side side() const { return side_; }
  int unum() const { return unum_; }
  std::vector<long long> divergence_resets() const;
  std::vector<long long> jump_resets() const;
  std::vector<long long> rejected() const;
  // Ball percepts as sent, for percepts.csv: now, distance, horizontal, vertical.
  const std::vector<std::array<std::string, 4>>& ball_rows() const { return ball_rows_; }

 private:
  NaoAgent(const NaoAgentSetup& s, const motion::NaoModel& model, agent::WorldModel wm);
  void Act();
  bool walking() const { return setup_.behavior != Behavior::kStand; }
  void Decide();

  NaoAgentSetup setup_;
  motion::NaoModel model_;
  agent::WorldModel wm_;
  agent::SoccerAgent soccer_;
  std::optional<keepaway::KeeperAgent> keeper_;
  std::optional<keepaway::TakerAgent> taker_;
  keepaway::KeeperDecisions* decisions_ = nullptr;
  motion::MotionEngine engine_;
  bool paused_ = false;
  motion::BodyController body_;
  motion::BodySensors sensed_;
  simspark::SexpDoc doc_;
  simspark::AgentMessage msg_, scratch_;
  sim::Percepts percepts_;
  sim::Command cmd_;
  std::string reply_;
  SessionCounts counts_;
  std::vector<CycleRecord> cycles_;
  std::vector<std::array<std::string, 4>> ball_rows_;
  simspark::Side side_ = simspark::Side::kNone;
  int unum_ = 0;
  std::optional<double> last_now_;
  double last_frame_s_ = -1e9;
  bool in_view_ = false, scoring_ = false, started_ = false;
};

}  // namespace ka::live
