#include "exp/keepaway_episode.h"

#include <cmath>
#include <memory>

#include "agent/world_model.h"
#include "exp/pass_follow.h"
#include "keepaway/agents.h"
#include "sim/simulator.h"
#include "track/factory.h"

namespace ka::exp {

namespace {

// Random streams of an episode, fixed numbers (docs/keepaway.md).
constexpr std::uint64_t kStreamStart = 21;
constexpr std::uint64_t kStreamWorld = 22;
constexpr std::uint64_t kStreamPolicy = 23;

Rng EpisodeRoot(std::uint64_t seed, int episode) { return Rng(seed).Split(static_cast<std::uint64_t>(episode)); }

// Counts decisions and remembers when each keeper decided to pass, then forwards.
class Recorder final : public keepaway::EpisodeObserver {
 public:
  Recorder(int keepers, keepaway::EpisodeObserver* next, KeepawayEpisodeOutcome* out, EpisodeRecording* recording)
      : pass_decision_s(static_cast<std::size_t>(keepers), 0), next_(next), out_(out), recording_(recording) {}
  void OnDecision(const keepaway::DecisionRecord& d) override {
    ++out_->decisions;
    if (d.action == 0) ++out_->hold_decisions;
    else ++out_->pass_decisions, pass_decision_s[d.keeper] = d.time_s;
    if (recording_) recording_->Decision(d.keeper, d.action);
    if (next_) next_->OnDecision(d);
  }
  void OnEpisodeEnd(const keepaway::EpisodeEndRecord& e) override {
    if (next_) next_->OnEpisodeEnd(e);
  }
  std::vector<double> pass_decision_s;

 private:
  keepaway::EpisodeObserver* next_;
  KeepawayEpisodeOutcome* out_;
  EpisodeRecording* recording_;
};

}  // namespace


keepaway::EpisodeStart KeepawayStart(const Config& c, std::uint64_t seed, int episode) {
  Rng rng = EpisodeRoot(seed, episode).Split(kStreamStart);
  return keepaway::DrawStart(c.keepaway, rng);
}

Rng KeepawayPolicyStream(std::uint64_t seed, int episode) { return EpisodeRoot(seed, episode).Split(kStreamPolicy); }

Result<KeepawayEpisodeOutcome> RunKeepawayEpisode(const Config& c, const KeepawayEpisodeSpec& spec,
                                                  std::span<keepaway::KeeperPolicy* const> policies,
                                                  keepaway::EpisodeObserver* observer,
                                                  EpisodeRecording* recording) {
  const keepaway::KeepawayParams& kp = c.keepaway;
  const int nk = kp.keepers, nt = kp.takers, n = nk + nt;
  if (static_cast<int>(policies.size()) != nk) return Status::Error("one keeper policy per keeper is needed");
  const Rng root = EpisodeRoot(spec.seed, spec.episode);

  // the world: keepers on the left team, takers on the right, the ball near keeper 1
  const keepaway::EpisodeStart start = KeepawayStart(c, spec.seed, spec.episode);
  sim::Simulator sim(c.sim, root.Split(kStreamWorld).NextU64());
  std::vector<Pose2> poses = start.keepers;
  poses.insert(poses.end(), start.takers.begin(), start.takers.end());
  for (int i = 0; i < n; ++i)
    sim.BeamRobot(i < nk ? sim::Team::kLeft : sim::Team::kRight, i < nk ? i + 1 : i - nk + 1, poses[i]);
  sim.PlaceBall({start.ball.x, start.ball.y, c.sim.ball.rest_height_m});

  // one world model per player, each with its own tracker
  const agent::WorldModel::Config wmc = MakeWorldModelConfig(c);
  std::vector<std::unique_ptr<agent::WorldModel>> wms;
  for (int i = 0; i < n; ++i) {
    auto t = track::MakeTracker(i < nk ? spec.tracker : spec.taker_tracker, c.track);
    if (!t.ok()) return t.status();
    std::vector<std::unique_ptr<track::BallTracker>> ts;
    ts.push_back(std::move(t).value());
    wms.push_back(std::make_unique<agent::WorldModel>(wmc, std::move(ts), 0));
    wms.back()->Reset(poses[i], 0);  // the agent believes the commanded beam; the server's noise is unknown to it
  }
  std::vector<keepaway::KeeperAgent> keepers;
  std::vector<keepaway::TakerAgent> takers;
  for (int k = 0; k < nk; ++k) keepers.emplace_back(kp, c.skill, k);
  for (int j = 0; j < nt; ++j) takers.emplace_back(kp, c.skill, j);

  KeepawayEpisodeOutcome out;
  out.episode = spec.episode;
  Recorder recorder(nk, observer, &out, recording);
  keepaway::KeeperDecisions decisions(policies, KeepawayPolicyStream(spec.seed, spec.episode), &recorder);
  keepaway::Referee referee(kp);
  referee.Reset(0);
  decisions.StartEpisode(0);

  std::vector<sim::Percepts> per(static_cast<std::size_t>(n));
  std::vector<Vec2> true_keepers(static_cast<std::size_t>(nk)), true_takers(static_cast<std::size_t>(nt));
  PassFollower pass(keepaway::MakeRegion(kp));
  long long last_kicks = 0;
  keepaway::EndReason reason = keepaway::EndReason::kNone;
  double err_sum = 0;
  long long err_n = 0, unseen_n = 0;
  while (reason == keepaway::EndReason::kNone) {
    // every player senses, updates its beliefs and acts
    for (int i = 0; i < n; ++i) {
      sim.Sense(i, &per[i]);
      wms[i]->Update(per[i]);
      const sim::Command cmd =
          i < nk ? keepers[i].Act(*wms[i], per[i], decisions) : takers[i - nk].Act(*wms[i], per[i]);
      sim.Act(i, cmd);
      // players acting on a ball heard from a teammate (the paper's fallback)
      if (wms[i]->ball_known() && wms[i]->ball_from_hearing()) ++out.heard_ball_cycles;
      // how well the keepers know the ball (evaluation only: the agents never see this)
      if (i < nk && wms[i]->ball_known()) {
        err_sum += Distance(wms[i]->ball(), XY(sim.truth().ball.pos));
        ++err_n;
        unseen_n += wms[i]->time_since_ball_seen() > 0.07;
      }
    }
    if (recording) {
      std::vector<RecordedAgent> agents;
      for (int i = 0; i < n; ++i)
        agents.push_back(i < nk ? RecordedAgent{wms[i].get(), std::string(keepaway::KeeperRoleName(keepers[i].role())),
                                                keepers[i].pass_receiver().value_or(-1)}
                                : RecordedAgent{wms[i].get(), "taker", -1});
      recording->Cycle(sim.truth(), agents);
    }
    sim.Step();
    ++out.cycles;

    // the true state, for the referee and the pass statistics
    const sim::WorldTruth& truth = sim.truth();
    for (int i = 0; i < n; ++i) (i < nk ? true_keepers[i] : true_takers[i - nk]) = truth.robots[i].state.pose.p;
    const Vec2 ball = XY(truth.ball.pos);
    if (truth.kicks > last_kicks) {
      // a keeper's kick met the ball: follow it
      last_kicks = truth.kicks;
      const int kicker = truth.last_touch;
      if (kicker >= 0 && kicker < nk)
        pass.Kick(kicker, keepers[kicker].pass_receiver().value_or(-1), truth.time_s - recorder.pass_decision_s[kicker],
                  Norm(XY(truth.ball.vel)), ball);
    } else {
      pass.Update(ball, Norm(XY(truth.ball.vel)), true_keepers, true_takers);
    }
    reason = referee.Update({truth.time_s, ball, true_keepers, true_takers});
  }
  pass.Finish(XY(sim.truth().ball.pos));
  out.passes = pass.passes();

  // the terminal updates
  decisions.EndEpisode(referee.end_s(), reason);
  out.start_s = referee.start_s();
  out.end_s = referee.end_s();
  out.duration_s = referee.duration_s();
  out.reason = reason;
  out.kicks = sim.truth().kicks;
  out.kick_misses = sim.truth().kick_misses;
  out.falls = sim.truth().falls;
  out.keeper_ball_error_m = err_n > 0 ? err_sum / static_cast<double>(err_n) : 0.0;
  out.keeper_ball_unseen = err_n > 0 ? static_cast<double>(unseen_n) / static_cast<double>(err_n) : 0.0;
  return out;
}

}  // namespace ka::exp
