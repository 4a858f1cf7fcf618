// The keepaway players. A keeper in possession asks its policy for an
// action (through KeeperDecisions) and runs HOLD-BALL or PASS-BALL(k); the
// keeper that believes itself fastest to a loose ball runs GOTO-BALL; the
// others GET-OPEN. A taker heads straight for the ball.
//
// Players act on their own world model alone: the ball from their tracker,
// themselves from self-localization, the others from the latest percepts of
// them (remembered beyond the world model's timeout). The head keeps the
// ball in view and, every KeeperSkillParams::glance_interval_s while the
// ball is not about to be kicked and not believed to be rolling, glances at
// the player seen longest ago (holding: the taker first; every
// glances_per_landmark-th time a landmark, for self-localization); with a
// 120 degree cone, what a player does not look at it does not see.
#pragma once

#include <optional>
#include <vector>

#include "agent/skills.h"
#include "agent/world_model.h"
#include "keepaway/decisions.h"
#include "keepaway/skills.h"
#include "keepaway/state.h"
#include "keepaway/task.h"
#include "sim/io/command.h"
#include "sim/io/percept.h"

namespace ka::keepaway {

// Where a player believes the others are: keepers by index (uniform number
// - 1), takers by index; its own entry stays unknown.
struct PlayerMemory {
  std::vector<PlayerView> keepers, takers;
  void Reset(int num_keepers, int num_takers);
  // Takes the world model's latest beliefs; `keeper_team` is the observer's side.
  void Update(const agent::WorldModel& wm, bool keeper_team);
};

enum class KeeperRole { kSearch, kHold, kPass, kGotoBall, kGetOpen };
std::string_view KeeperRoleName(KeeperRole r);

class KeeperAgent {
 public:
  KeeperAgent(const KeepawayParams& p, const agent::SkillParams& sp, int index);
  // A new episode (the world model is reset by the caller).
  void Reset();
  // One cycle: the world model has taken `per`. Decisions go through `decisions`.
  sim::Command Act(const agent::WorldModel& wm, const sim::Percepts& per, KeeperDecisions& decisions);
  // The same cycle in two halves, for a caller that takes the decision
  // itself (Act is Prepare, the decision, Finish): Prepare returns the state
  // when this keeper must decide now (null otherwise, valid until Finish);
  // Finish ends the cycle with `action` (0 hold, a >= 1 pass to the a-th
  // nearest teammate; read only when Prepare asked for a decision).
  const KeepawayState* Prepare(const agent::WorldModel& wm, const sim::Percepts& per);
  sim::Command Finish(const agent::WorldModel& wm, const sim::Percepts& per, int action);

  KeeperRole role() const { return role_; }
  int index() const { return index_; }
  // The keeper index the running pass aims at, if passing.
  std::optional<int> pass_receiver() const;
  const PlayerMemory& memory() const { return memory_; }
  // The keeper believes it is in possession (nearest keeper, ball close).
  bool InPossession(const Beliefs& b, double now_s) const;
  // The keeper believes it is the fastest keeper to the ball, met at `intercept`.
  bool FastestToBall(const Beliefs& b, Vec2 intercept, double now_s) const;
  // The decision view from this keeper's beliefs; empty when a player is unknown.
  std::optional<DecisionView> View(const Beliefs& b) const;

 private:
  enum class Action { kNone, kHold, kPass };
  void Head(const agent::WorldModel& wm, const sim::Percepts& per, bool may_glance, sim::Command* cmd);
  void ChooseOpenTarget(const Beliefs& b, double now_s);
  std::optional<Vec2> NearestTaker(Vec2 from) const;

  KeepawayParams p_;
  agent::SkillParams sp_;
  int index_;
  Region region_;
  agent::HeadController head_;
  PlayerMemory memory_;
  KeeperRole role_ = KeeperRole::kSearch;
  Action action_ = Action::kNone;
  double action_start_s_ = 0;
  int receiver_ = -1;        // keeper index of the pass's receiver
  bool kick_sent_ = false, kick_busy_seen_ = false;
  double kick_sent_s_ = 0;
  double recover_until_s_ = -1;
  double last_glance_s_ = 0;
  int glances_ = 0;
  std::optional<Vec2> open_target_;
  double open_chosen_s_ = -1e9;
  // the cycle between Prepare and Finish
  sim::Command cmd_;
  Beliefs beliefs_;
  bool cycle_done_ = false;   // the command is complete (searching, fallen)
  bool deciding_ = false;     // Prepare asked for a decision
  KeepawayState state_;
};

class TakerAgent {
 public:
  TakerAgent(const KeepawayParams& p, const agent::SkillParams& sp, int index)
      : p_(p), sp_(sp), head_(sp), index_(index) {}
  void Reset() { head_ = agent::HeadController(sp_); }
  // Heads straight for the ball; the head keeps it in view, with landmark glances.
  sim::Command Act(const agent::WorldModel& wm, const sim::Percepts& per);
  int index() const { return index_; }

 private:
  KeepawayParams p_;
  agent::SkillParams sp_;
  agent::HeadController head_;
  int index_;
};

}  // namespace ka::keepaway
