#include "keepaway/agents.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ka::keepaway {

void PlayerMemory::Reset(int num_keepers, int num_takers) {
  keepers.assign(static_cast<std::size_t>(num_keepers), {});
  takers.assign(static_cast<std::size_t>(num_takers), {});
}

void PlayerMemory::Update(const agent::WorldModel& wm, bool keeper_team) {
  for (const agent::PlayerBelief& b : wm.players()) {
    // my teammates are keepers if I am one
    const bool is_keeper = b.teammate == keeper_team;
    auto& list = is_keeper ? keepers : takers;
    const int i = b.unum - 1;
    if (i < 0 || i >= static_cast<int>(list.size())) continue;
    if (b.time_s >= list[i].time_s) list[i] = {true, b.pos, b.time_s};
  }
}

std::string_view KeeperRoleName(KeeperRole r) {
  switch (r) {
    case KeeperRole::kSearch: return "search";
    case KeeperRole::kHold: return "hold";
    case KeeperRole::kPass: return "pass";
    case KeeperRole::kGotoBall: return "goto-ball";
    case KeeperRole::kGetOpen: return "get-open";
  }
  return "search";
}

KeeperAgent::KeeperAgent(const KeepawayParams& p, const agent::SkillParams& sp, int index)
    : p_(p), sp_(sp), index_(index), region_(MakeRegion(p)), head_(sp) {
  Reset();
}

void KeeperAgent::Reset() {
  head_ = agent::HeadController(sp_);
  memory_.Reset(p_.keepers, p_.takers);
  role_ = KeeperRole::kSearch;
  action_ = Action::kNone;
  receiver_ = -1;
  kick_sent_ = kick_busy_seen_ = false;
  recover_until_s_ = -1;
  last_glance_s_ = 0;
  glances_ = 0;
  open_target_.reset();
  open_chosen_s_ = -1e9;
}

std::optional<int> KeeperAgent::pass_receiver() const {
  if (action_ != Action::kPass) return std::nullopt;
  return receiver_;
}

std::optional<Vec2> KeeperAgent::NearestTaker(Vec2 from) const {
  std::optional<Vec2> best;
  for (const PlayerView& t : memory_.takers)
    if (t.known && (!best || Distance(t.pos, from) < Distance(*best, from))) best = t.pos;
  return best;
}

bool KeeperAgent::InPossession(const Beliefs& b, double now) const {
  const Vec2 ball = b.ball;
  const double mine = Distance(b.self.p, ball);
  if (mine > p_.skill.possession_distance_m) return false;
  // no teammate seen recently is nearer (ties to the lower index)
  for (int k = 0; k < static_cast<int>(memory_.keepers.size()); ++k) {
    const PlayerView& v = memory_.keepers[k];
    if (k == index_ || !v.known || now - v.time_s > p_.skill.fresh_player_s) continue;
    const double theirs = Distance(v.pos, ball);
    if (theirs < mine || (theirs == mine && k < index_)) return false;
  }
  return true;
}

bool KeeperAgent::FastestToBall(const Beliefs& b, Vec2 at, double now) const {
  const double mine = TimeToReach(b.self, at, p_.skill);
  // teammates' headings are not known: their time is the walk alone
  for (int k = 0; k < static_cast<int>(memory_.keepers.size()); ++k) {
    const PlayerView& v = memory_.keepers[k];
    if (k == index_ || !v.known || now - v.time_s > p_.skill.fresh_player_s) continue;
    const double theirs = std::sqrt(SquaredNorm(v.pos - at)) / p_.skill.walk_speed_mps;
    if (theirs < mine - p_.skill.fastest_margin_s || (std::abs(theirs - mine) <= p_.skill.fastest_margin_s && k < index_))
      return false;
  }
  return true;
}

std::optional<DecisionView> KeeperAgent::View(const Beliefs& b) const {
  DecisionView v;
  v.self = b.self;
  v.ball = b.ball;
  v.centre = region_.centre();
  for (int k = 0; k < static_cast<int>(memory_.keepers.size()); ++k) {
    if (k == index_) continue;
    if (!memory_.keepers[k].known) return std::nullopt;
    v.teammates.push_back(memory_.keepers[k].pos);
  }
  for (const PlayerView& t : memory_.takers) {
    if (!t.known) return std::nullopt;
    v.takers.push_back(t.pos);
  }
  return v;
}

void KeeperAgent::Head(const agent::WorldModel& wm, const sim::Percepts& per, bool may_glance, sim::Command* cmd) {
  const double now = wm.time_s();
  // time for a glance: the player seen longest ago, or now and then a landmark
  if (may_glance && !head_.glancing() && now - last_glance_s_ >= p_.skill.glance_interval_s && wm.ball_known() &&
      wm.time_since_ball_seen() < p_.skill.glance_fresh_ball_s) {
    last_glance_s_ = now;
    ++glances_;
    std::optional<Vec2> target;
    if (glances_ % p_.skill.glances_per_landmark == 0) {
      const double ball_dir = Heading(wm.ball_local());
      double best = 1e9;
      for (const Vec3& l : wm.field().landmarks) {
        const Vec2 local = ToLocal(wm.self(), {l.x, l.y});
        const double off = std::abs(NormalizeAngle(Heading(local) - ball_dir));
        if (std::abs(Heading(local)) > p_.skill.landmark_reach_rad || off < sp_.glance_min_offset_rad ||
            Norm(local) > wm.config().localizer.max_landmark_distance_m)
          continue;
        if (off < best) best = off, target = Vec2{l.x, l.y};
      }
    } else {
      double oldest = std::numeric_limits<double>::infinity();
      auto consider = [&](const PlayerView& v, int self_skip, int k) {
        if (k == self_skip) return;
        const Vec2 at = v.known ? v.pos : region_.centre();
        if (std::abs(Heading(ToLocal(wm.self(), at))) > p_.skill.glance_reach_rad) return;
        const double t = v.known ? v.time_s : -1e9;
        if (t < oldest) oldest = t, target = at;
      };
      for (int j = 0; j < static_cast<int>(memory_.takers.size()); ++j) consider(memory_.takers[j], -1, j);
      // holding, the taker matters most: the teammates only when no taker needs a look
      if (role_ != KeeperRole::kHold || !target)
        for (int k = 0; k < static_cast<int>(memory_.keepers.size()); ++k) consider(memory_.keepers[k], index_, k);
    }
    if (target) head_.GlanceAt(now, *target);
  }
  head_.Control(wm, per, false, cmd);
}

void KeeperAgent::ChooseOpenTarget(const Beliefs& b, double now) {
  const Vec2 ball = b.ball;
  // the receivers other than the one nearest the ball (believed to hold it)
  std::vector<Vec2> takers, others;
  for (const PlayerView& t : memory_.takers)
    if (t.known) takers.push_back(t.pos);
  int holder = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < static_cast<int>(memory_.keepers.size()); ++k) {
    const PlayerView& v = memory_.keepers[k];
    if (k == index_ || !v.known) continue;
    if (SquaredNorm(v.pos - ball) < nearest) nearest = SquaredNorm(v.pos - ball), holder = k;
  }
  for (int k = 0; k < static_cast<int>(memory_.keepers.size()); ++k)
    if (k != index_ && k != holder && memory_.keepers[k].known) others.push_back(memory_.keepers[k].pos);
  GetOpenInput in{ball, b.self, takers, others, region_.half_length_m, region_.half_width_m, open_target_};
  open_target_ = GetOpenTarget(in, p_.skill);
  open_chosen_s_ = now;
}

sim::Command KeeperAgent::Act(const agent::WorldModel& wm, const sim::Percepts& per, KeeperDecisions& decisions) {
  const KeepawayState* s = Prepare(wm, per);
  return Finish(wm, per, s ? decisions.Decide(index_, wm.time_s(), s->vars) : 0);
}

const KeepawayState* KeeperAgent::Prepare(const agent::WorldModel& wm, const sim::Percepts& per) {
  cmd_ = sim::Command{};
  cycle_done_ = deciding_ = false;
  sim::Command& cmd = cmd_;
  const double now = wm.time_s();
  memory_.Update(wm, true);
  // broadcast the ball in turn: one keeper every second cycle, what a listener can hear (SimSpark)
  if (per.cycle % (2 * p_.keepers) == 2 * index_) cmd.say = wm.SayMessage();

  // a lost ball: turn in place while the head sweeps
  if (!wm.ball_known() || wm.time_since_ball_informed() > p_.skill.lost_ball_s) {
    action_ = Action::kNone;
    role_ = KeeperRole::kSearch;
    head_.Control(wm, per, false, &cmd);
    if (!per.fallen) cmd.walk.omega_rps = p_.skill.search_turn_rps;
    cycle_done_ = true;
    return nullptr;
  }
  beliefs_ = TakeBeliefs(wm);
  const Beliefs& b = beliefs_;
  const Vec2 ball = b.ball;
  const double ball_dist = Distance(b.self.p, ball);

  // the running action: a pass ends when its kick motion is over, a hold after its duration
  if (action_ == Action::kPass && kick_sent_) {
    if (per.motion_busy) kick_busy_seen_ = true;
    if ((kick_busy_seen_ && !per.motion_busy) || (!kick_busy_seen_ && now - kick_sent_s_ > p_.skill.kick_start_timeout_s)) {
      action_ = Action::kNone;
      recover_until_s_ = now + p_.skill.pass_recover_s;
    }
  } else if (action_ == Action::kHold && now - action_start_s_ >= p_.hold_duration_s - 1e-9) {
    action_ = Action::kNone;
  }
  if (action_ != Action::kNone && !(action_ == Action::kPass && kick_sent_) && ball_dist > p_.skill.lose_distance_m)
    action_ = Action::kNone;
  if (per.fallen) {
    head_.Control(wm, per, false, &cmd);
    cycle_done_ = true;
    return nullptr;
  }

  // in possession and free: decide (a keeper that does not know where everyone is holds)
  if (action_ == Action::kNone && now >= recover_until_s_ && !per.motion_busy && InPossession(b, now)) {
    action_start_s_ = now;
    action_ = Action::kHold;
    if (auto view = View(b)) {
      state_ = ComputeState(*view);
      deciding_ = true;
      return &state_;
    }
  }
  return nullptr;
}

sim::Command KeeperAgent::Finish(const agent::WorldModel& wm, const sim::Percepts& per, int a) {
  if (cycle_done_) return cmd_;
  sim::Command& cmd = cmd_;
  const Beliefs& b = beliefs_;
  const double now = wm.time_s();
  const Vec2 ball = b.ball;
  const double ball_dist = Distance(b.self.p, ball);
  if (deciding_) {
    deciding_ = false;
    KA_CHECK(a >= 0 && a < NumActions(p_.keepers));
    if (a >= 1) {
      action_ = Action::kPass;
      const int t = state_.teammate_order[static_cast<std::size_t>(a - 1)];
      receiver_ = t < index_ ? t : t + 1;  // view.teammates skips this keeper
      kick_sent_ = kick_busy_seen_ = false;
    }
  }

  // run the action or the off-ball role
  bool may_glance = true;
  if (action_ == Action::kHold) {
    role_ = KeeperRole::kHold;
    const Vec2 at = PredictBall(b, p_.skill, p_.skill.hold_lead_s);
    cmd.walk = HoldBall(wm, sp_, p_.skill, at, NearestTaker(at));
  } else if (action_ == Action::kPass) {
    role_ = KeeperRole::kPass;
    may_glance = false;
    if (!kick_sent_) {
      const PassStep step = PassBall(wm, sp_, p_.skill, memory_.keepers[receiver_].pos);
      cmd.walk = step.walk;
      if (step.kick && !per.motion_busy) {
        cmd.kick = step.kick;
        kick_sent_ = true;
        kick_sent_s_ = now;
      }
    }
  } else if (const Vec2 at = InterceptPoint(b, p_.skill); now >= recover_until_s_ && FastestToBall(b, at, now)) {
    role_ = KeeperRole::kGotoBall;
    may_glance = ball_dist > p_.skill.goto_glance_min_m;
    cmd.walk = GotoBall(wm, sp_, p_.skill, at);
  } else {
    role_ = KeeperRole::kGetOpen;
    if (!open_target_ || now - open_chosen_s_ >= p_.skill.getopen_period_s - 1e-9) ChooseOpenTarget(b, now);
    cmd.walk = GetOpen(wm, sp_, ball, *open_target_);
  }
  // a ball believed to be rolling is not let out of sight
  Head(wm, per, may_glance && SquaredNorm(b.ball_vel) < p_.skill.glance_max_ball_speed_mps * p_.skill.glance_max_ball_speed_mps, &cmd);
  return cmd;
}

sim::Command TakerAgent::Act(const agent::WorldModel& wm, const sim::Percepts& per) {
  sim::Command cmd;
  const bool lost = !wm.ball_known() || wm.time_since_ball_informed() > p_.skill.lost_ball_s;
  head_.Control(wm, per, !lost && Norm(wm.ball_local()) > p_.skill.taker_glance_min_m, &cmd);
  if (per.fallen) return cmd;
  // search, or straight for the ball
  if (lost) {
    cmd.walk.omega_rps = p_.skill.search_turn_rps;
    return cmd;
  }
  const Vec2 ball = wm.ball();
  cmd.walk = agent::WalkTo(wm, sp_, ball, Heading(ball - wm.self().p));
  return cmd;
}

}  // namespace ka::keepaway
