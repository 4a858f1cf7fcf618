// The SMDP bookkeeping of an episode: which keeper decided when, in what
// state, with which action and reward, and the terminal update at the end.
// The episode runner calls Decide whenever a keeper in possession needs an
// action and EndEpisode once; an observer sees every decision and the end,
// so a learning loop or a log can be driven through it.
//
// Rewards (the paper, Section IV-B): a decision's reward is the simulated
// time from that keeper's previous decision to this one; the terminal
// reward is the time from its last decision to the episode's end. So the
// rewards of keeper k (every Step reward plus its terminal reward) sum to
// the episode length minus the time before keeper k's first decision; a
// keeper that never decided gets nothing.
#pragma once

#include <span>
#include <vector>

#include "core/rng.h"
#include "keepaway/policy.h"
#include "keepaway/task.h"

namespace ka::keepaway {

struct DecisionRecord {
  int keeper = 0;            // 0-based keeper index (uniform number - 1)
  double time_s = 0;         // simulated time of the decision
  std::vector<double> state; // the state variables (state.h)
  int action = 0;            // 0 hold, a >= 1 pass to the a-th nearest teammate
  bool first = false;        // the keeper's first decision of the episode
  double reward_s = 0;       // earned by the keeper's previous decision (0 when first)
};

struct EpisodeEndRecord {
  double start_s = 0, end_s = 0;
  EndReason reason = EndReason::kNone;
  std::vector<bool> decided;          // per keeper: took at least one decision
  std::vector<double> terminal_reward_s;  // per keeper: end - last decision (0 if it never decided)
};

class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void OnDecision(const DecisionRecord& /*d*/) {}
  virtual void OnEpisodeEnd(const EpisodeEndRecord& /*e*/) {}
};

class KeeperDecisions {
 public:
  // `policies[k]` decides for keeper k; `rng` is the exploration stream
  // (split per keeper); `observer` may be null.
  KeeperDecisions(std::span<KeeperPolicy* const> policies, const Rng& rng, EpisodeObserver* observer);
  void StartEpisode(double start_s);
  // Keeper k decides at `time_s` (non-decreasing for each keeper).
  int Decide(int keeper, double time_s, std::span<const double> state);
  // The episode ended: terminal updates for every keeper that decided. Once.
  void EndEpisode(double end_s, EndReason reason);

  int num_keepers() const { return static_cast<int>(policies_.size()); }
  long long decisions(int k) const { return count_[k]; }
  double first_decision_s(int k) const { return first_s_[k]; }
  // Sum of the rewards handed to keeper k so far (terminal included after the end).
  double reward_sum(int k) const { return reward_sum_[k]; }
  bool ended() const { return ended_; }

 private:
  std::vector<KeeperPolicy*> policies_;
  std::vector<Rng> rngs_;
  EpisodeObserver* observer_;
  double start_s_ = 0;
  std::vector<double> last_s_, first_s_, reward_sum_;
  std::vector<long long> count_;
  bool ended_ = false;
  DecisionRecord record_;
};

}  // namespace ka::keepaway
