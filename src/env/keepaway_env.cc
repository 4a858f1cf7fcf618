#include "env/keepaway_env.h"

#include <utility>

#include "keepaway/state.h"
#include "track/factory.h"

namespace ka::env {

namespace {

// Random streams of an episode, fixed numbers (docs/keepaway.md).
constexpr std::uint64_t kStreamStart = 21;
constexpr std::uint64_t kStreamWorld = 22;
constexpr std::uint64_t kStreamPolicy = 23;

Rng EpisodeRoot(std::uint64_t seed, int episode) { return Rng(seed).Split(static_cast<std::uint64_t>(episode)); }

}  // namespace

keepaway::EpisodeStart KeepawayStart(const keepaway::KeepawayParams& p, std::uint64_t seed, int episode) {
  Rng rng = EpisodeRoot(seed, episode).Split(kStreamStart);
  return keepaway::DrawStart(p, rng);
}

Rng KeepawayPolicyStream(std::uint64_t seed, int episode) { return EpisodeRoot(seed, episode).Split(kStreamPolicy); }

std::uint64_t KeepawayWorldSeed(std::uint64_t seed, int episode) {
  return EpisodeRoot(seed, episode).Split(kStreamWorld).NextU64();
}

Result<KeepawayGame> KeepawayGame::Create(const KeepawaySetup& setup, std::uint64_t seed, const std::string& tracker,
                                          const std::string& taker_tracker) {
  KA_RETURN_IF_ERROR(setup.keepaway.Validate());
  KA_RETURN_IF_ERROR(track::MakeTracker(tracker, setup.track).status());
  KA_RETURN_IF_ERROR(track::MakeTracker(taker_tracker, setup.track).status());
  KeepawayGame g;
  g.setup_ = std::make_shared<const KeepawaySetup>(setup);
  g.seed_ = seed;
  g.tracker_ = tracker;
  g.taker_tracker_ = taker_tracker;
  return g;
}

int KeepawayGame::num_actions() const { return keepaway::NumActions(keepers()); }
int KeepawayGame::num_state_vars() const { return keepaway::NumStateVars(keepers(), takers()); }

KeepawayEpisode::KeepawayEpisode(const KeepawayGame& game, int episode)
    : game_(game),
      sim_(game.setup().sim, KeepawayWorldSeed(game.seed(), episode)),
      referee_(game.setup().keepaway),
      pass_(keepaway::MakeRegion(game.setup().keepaway)),
      contact_(game.setup().keepaway.contact) {
  out_.episode = episode;
}

Result<KeepawayEpisode> KeepawayEpisode::Create(const KeepawayGame& game, int episode, EpisodeListener* listener) {
  if (episode < 0) return Status::Error("an episode index is at least 0 (got " + std::to_string(episode) + ")");
  const KeepawaySetup& s = game.setup();
  const keepaway::KeepawayParams& kp = s.keepaway;
  const int nk = kp.keepers, nt = kp.takers, n = nk + nt;
  KeepawayEpisode e(game, episode);
  e.listener_ = listener;

  // the world: keepers on the left team, takers on the right, the ball near keeper 1
  const keepaway::EpisodeStart start = KeepawayStart(kp, game.seed(), episode);
  std::vector<Pose2> poses = start.keepers;
  poses.insert(poses.end(), start.takers.begin(), start.takers.end());
  for (int i = 0; i < n; ++i)
    e.sim_.BeamRobot(i < nk ? sim::Team::kLeft : sim::Team::kRight, i < nk ? i + 1 : i - nk + 1, poses[i]);
  e.sim_.PlaceBall({start.ball.x, start.ball.y, s.sim.ball.rest_height_m});

  // one world model per player, each with its own tracker
  e.wms_.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    auto t = track::MakeTracker(i < nk ? game.tracker() : game.taker_tracker(), s.track);
    if (!t.ok()) return t.status();
    std::vector<std::unique_ptr<track::BallTracker>> ts;
    ts.push_back(std::move(t).value());
    e.wms_.emplace_back(s.world_model, std::move(ts), 0);
    e.wms_.back().Reset(poses[i], 0);  // the agent believes the commanded beam; the server's noise is unknown to it
  }
  for (int k = 0; k < nk; ++k) e.keepers_.emplace_back(kp, s.skill, k);
  for (int j = 0; j < nt; ++j) e.takers_.emplace_back(kp, s.skill, j);
  e.referee_.Reset(0);

  e.per_.resize(static_cast<std::size_t>(n));
  e.true_keepers_.resize(static_cast<std::size_t>(nk));
  e.true_takers_.resize(static_cast<std::size_t>(nt));
  e.last_decision_s_.assign(static_cast<std::size_t>(nk), 0.0);
  e.pass_decision_s_.assign(static_cast<std::size_t>(nk), 0.0);
  e.terminal_s_.assign(static_cast<std::size_t>(nk), 0.0);
  e.decided_.assign(static_cast<std::size_t>(nk), false);
  e.Run();
  return e;
}

Status KeepawayEpisode::Act(int action) {
  if (ended_) return Status::Error("the episode has ended: no keeper decides any more");
  const int na = game_.num_actions();
  if (action < 0 || action >= na)
    return Status::Error("action " + std::to_string(action) + " is out of range: 0 (hold) to " +
                         std::to_string(na - 1) + " (pass to the nearest teammates)");
  const int k = decision_.keeper;
  ++out_.decisions;
  if (action == 0) ++out_.hold_decisions;
  else ++out_.pass_decisions, pass_decision_s_[static_cast<std::size_t>(k)] = decision_.time_s;
  last_decision_s_[static_cast<std::size_t>(k)] = decision_.time_s;
  decided_[static_cast<std::size_t>(k)] = true;
  if (listener_) listener_->OnAction(*this, k, action);
  const std::size_t i = static_cast<std::size_t>(player_);
  EndPlayer(keepers_[i].Finish(wms_[i], per_[i], action));
  Run();
  return Status::Ok();
}

void KeepawayEpisode::Run() {
  const int nk = game_.keepers(), n = num_players();
  while (!ended_) {
    // every player senses, updates its beliefs and acts
    while (player_ < n) {
      const std::size_t i = static_cast<std::size_t>(player_);
      sim_.Sense(player_, &per_[i]);
      wms_[i].Update(per_[i]);
      if (player_ < nk) {
        if (const keepaway::KeepawayState* s = keepers_[i].Prepare(wms_[i], per_[i])) {
          // a keeper in possession decides: the caller's turn
          const double now = wms_[i].time_s();
          decision_.keeper = player_;
          decision_.time_s = now;
          decision_.state = s->vars;
          decision_.first = !decided_[i];
          decision_.reward_s = decision_.first ? 0.0 : now - last_decision_s_[i];
          return;
        }
        EndPlayer(keepers_[i].Finish(wms_[i], per_[i], 0));
      } else {
        EndPlayer(takers_[i - static_cast<std::size_t>(nk)].Act(wms_[i], per_[i]));
      }
    }
    EndCycle();
  }
}

void KeepawayEpisode::EndPlayer(const sim::Command& cmd) {
  const int nk = game_.keepers();
  const std::size_t i = static_cast<std::size_t>(player_);
  sim_.Act(player_, cmd);
  const agent::WorldModel& wm = wms_[i];
  // players acting on a ball heard from a teammate (the paper's fallback)
  if (wm.ball_known() && wm.ball_from_hearing()) ++out_.heard_ball_cycles;
  // how well the keepers know the ball (evaluation only: the agents never see this)
  if (player_ < nk && wm.ball_known()) {
    err_sum_ += Distance(wm.ball(), XY(sim_.truth().ball.pos));
    ++err_n_;
    unseen_n_ += wm.time_since_ball_seen() > kBallUnseenS;
  }
  ++player_;
}

void KeepawayEpisode::EndCycle() {
  const int nk = game_.keepers(), n = num_players();
  if (listener_) listener_->OnCycle(*this);
  sim_.Step();
  ++out_.cycles;
  player_ = 0;

  // the true state, for the referee and the pass statistics
  const sim::WorldTruth& truth = sim_.truth();
  robots_at_.resize(static_cast<std::size_t>(n));
  robots_lying_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const sim::RobotState& r = truth.robots[static_cast<std::size_t>(i)].state;
    (i < nk ? true_keepers_[static_cast<std::size_t>(i)] : true_takers_[static_cast<std::size_t>(i - nk)]) = r.pose.p;
    robots_at_[static_cast<std::size_t>(i)] = r.pose.p;
    robots_lying_[static_cast<std::size_t>(i)] = r.fallen_timer >= 0;
  }
  contact_.Update(truth.time_s, robots_at_, robots_lying_);
  const Vec2 ball = XY(truth.ball.pos);
  if (truth.kicks > last_kicks_) {
    // a keeper's kick met the ball: follow it
    last_kicks_ = truth.kicks;
    const int kicker = truth.last_touch;
    if (kicker >= 0 && kicker < nk)
      pass_.Kick(kicker, keepers_[static_cast<std::size_t>(kicker)].pass_receiver().value_or(-1),
                 truth.time_s - pass_decision_s_[static_cast<std::size_t>(kicker)], Norm(XY(truth.ball.vel)), ball);
  } else {
    pass_.Update(ball, Norm(XY(truth.ball.vel)), true_keepers_, true_takers_);
  }
  const keepaway::EndReason reason = referee_.Update({truth.time_s, ball, true_keepers_, true_takers_});
  if (reason != keepaway::EndReason::kNone) EndEpisode();
}

void KeepawayEpisode::EndEpisode() {
  ended_ = true;
  pass_.Finish(XY(sim_.truth().ball.pos));
  out_.passes = pass_.passes();
  out_.start_s = referee_.start_s();
  out_.end_s = referee_.end_s();
  out_.duration_s = referee_.duration_s();
  out_.reason = referee_.reason();
  out_.kicks = sim_.truth().kicks;
  out_.kick_misses = sim_.truth().kick_misses;
  out_.falls = sim_.truth().falls;
  out_.contact = contact_.counts();
  out_.keeper_ball_error_m = err_n_ > 0 ? err_sum_ / static_cast<double>(err_n_) : 0.0;
  out_.keeper_ball_unseen = err_n_ > 0 ? static_cast<double>(unseen_n_) / static_cast<double>(err_n_) : 0.0;
  // the terminal rewards: the time from each keeper's last decision to the end
  for (std::size_t k = 0; k < terminal_s_.size(); ++k)
    terminal_s_[k] = decided_[k] ? out_.end_s - last_decision_s_[k] : 0.0;
  decision_ = KeeperDecision{};
}

}  // namespace ka::env
