#include "keepaway/decisions.h"

namespace ka::keepaway {

KeeperDecisions::KeeperDecisions(std::span<KeeperPolicy* const> policies, const Rng& rng, EpisodeObserver* observer)
    : policies_(policies.begin(), policies.end()), observer_(observer) {
  for (std::size_t k = 0; k < policies_.size(); ++k) {
    KA_CHECK(policies_[k] != nullptr);
    rngs_.push_back(rng.Split(k));
  }
  StartEpisode(0);
}

void KeeperDecisions::StartEpisode(double start_s) {
  const std::size_t n = policies_.size();
  start_s_ = start_s;
  last_s_.assign(n, start_s);
  first_s_.assign(n, -1);
  reward_sum_.assign(n, 0);
  count_.assign(n, 0);
  ended_ = false;
}

int KeeperDecisions::Decide(int k, double time_s, std::span<const double> state) {
  KA_CHECK(k >= 0 && k < num_keepers());
  KA_CHECK_MSG(!ended_, "a decision after the episode's end");
  KA_CHECK(time_s >= last_s_[k]);
  // the first decision starts the keeper's episode; later ones earn the time since its previous one
  const bool first = count_[k] == 0;
  const double reward = first ? 0.0 : time_s - last_s_[k];
  const int a = first ? policies_[k]->StartEpisode(state, rngs_[k]) : policies_[k]->Step(reward, state, rngs_[k]);
  if (first) first_s_[k] = time_s;
  reward_sum_[k] += reward;
  last_s_[k] = time_s;
  ++count_[k];
  // report it
  if (observer_) {
    record_.keeper = k;
    record_.time_s = time_s;
    record_.state.assign(state.begin(), state.end());
    record_.action = a;
    record_.first = first;
    record_.reward_s = reward;
    observer_->OnDecision(record_);
  }
  return a;
}

void KeeperDecisions::EndEpisode(double end_s, EndReason reason) {
  KA_CHECK_MSG(!ended_, "the episode ended twice");
  ended_ = true;
  EpisodeEndRecord e;
  e.start_s = start_s_;
  e.end_s = end_s;
  e.reason = reason;
  // the terminal update of every keeper that decided
  for (int k = 0; k < num_keepers(); ++k) {
    const bool decided = count_[k] > 0;
    const double r = decided ? end_s - last_s_[k] : 0.0;
    KA_CHECK(r >= 0);
    if (decided) policies_[k]->EndEpisode(r);
    reward_sum_[k] += r;
    e.decided.push_back(decided);
    e.terminal_reward_s.push_back(r);
  }
  if (observer_) observer_->OnEpisodeEnd(e);
}

}  // namespace ka::keepaway
