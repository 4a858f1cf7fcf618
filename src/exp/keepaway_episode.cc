#include "exp/keepaway_episode.h"

#include <utility>

namespace ka::exp {

namespace {

// Hands every cycle and every action of an episode to a monitor recording.
class RecordingListener final : public env::EpisodeListener {
 public:
  explicit RecordingListener(EpisodeRecording* recording) : recording_(recording) {}
  void OnAction(const env::KeepawayEpisode&, int keeper, int action) override { recording_->Decision(keeper, action); }
  void OnCycle(const env::KeepawayEpisode& e) override {
    const int nk = e.game().keepers(), n = e.num_players();
    agents_.clear();
    for (int i = 0; i < n; ++i)
      agents_.push_back(i < nk ? RecordedAgent{&e.world_model(i), std::string(keepaway::KeeperRoleName(e.keeper(i).role())),
                                               e.keeper(i).pass_receiver().value_or(-1)}
                               : RecordedAgent{&e.world_model(i), "taker", -1});
    recording_->Cycle(e.truth(), agents_);
  }

 private:
  EpisodeRecording* recording_;
  std::vector<RecordedAgent> agents_;
};

}  // namespace

env::KeepawaySetup MakeKeepawaySetup(const Config& c) {
  return {c.sim, c.keepaway, c.skill, c.track, MakeWorldModelConfig(c)};
}

keepaway::EpisodeStart KeepawayStart(const Config& c, std::uint64_t seed, int episode) {
  return env::KeepawayStart(c.keepaway, seed, episode);
}

Rng KeepawayPolicyStream(std::uint64_t seed, int episode) { return env::KeepawayPolicyStream(seed, episode); }

Result<KeepawayEpisodeOutcome> RunKeepawayEpisode(const Config& c, const KeepawayEpisodeSpec& spec,
                                                  std::span<keepaway::KeeperPolicy* const> policies,
                                                  keepaway::EpisodeObserver* observer,
                                                  EpisodeRecording* recording) {
  if (static_cast<int>(policies.size()) != c.keepaway.keepers)
    return Status::Error("one keeper policy per keeper is needed");
  auto game = env::KeepawayGame::Create(MakeKeepawaySetup(c), spec.seed, spec.tracker, spec.taker_tracker);
  if (!game.ok()) return game.status();
  RecordingListener listener(recording);
  auto created = env::KeepawayEpisode::Create(game.value(), spec.episode, recording ? &listener : nullptr);
  if (!created.ok()) return created.status();
  env::KeepawayEpisode& e = created.value();

  // every decision asked of the deciding keeper's policy, then the terminal updates
  keepaway::KeeperDecisions decisions(policies, KeepawayPolicyStream(spec.seed, spec.episode), observer);
  decisions.StartEpisode(0);
  while (!e.done()) {
    const env::KeeperDecision& d = e.decision();
    KA_RETURN_IF_ERROR(e.Act(decisions.Decide(d.keeper, d.time_s, d.state)));
  }
  decisions.EndEpisode(e.outcome().end_s, e.reason());
  return e.outcome();
}

}  // namespace ka::exp
