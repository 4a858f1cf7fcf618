// Keeper policies behind one interface in the SMDP shape of the keepaway
// framework (startEpisode / step / endEpisode, keepaway-facts.md 1.3): the
// paper's baselines random, always-hold and hand-coded, and an adapter that
// puts an rl::SmdpLearner behind the same interface.
//
// One policy object per keeper. Only the keeper in possession decides; the
// reward passed to Step is the simulated time since that keeper's previous
// decision, and EndEpisode gets the time from its last decision to the end
// (the paper, Section IV-B). Actions: 0 is HOLD-BALL, a >= 1 is PASS-BALL to
// the a-th nearest teammate (see state.h).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/rng.h"
#include "core/status.h"
#include "keepaway/state.h"
#include "rl/learner.h"

namespace ka::keepaway {

class KeeperPolicy {
 public:
  virtual ~KeeperPolicy() = default;
  // The name the factory and the outputs use.
  virtual std::string_view name() const = 0;
  // The keeper's first decision of an episode, in `state`.
  virtual int StartEpisode(std::span<const double> state, Rng& rng) = 0;
  // A later decision; `reward_s` is what the previous one earned.
  virtual int Step(double reward_s, std::span<const double> state, Rng& rng) = 0;
  // The episode ended `reward_s` after this keeper's last decision. Called
  // only for keepers that decided in the episode.
  virtual void EndEpisode(double reward_s) = 0;
};

// Uniformly random among HOLD-BALL and every pass, at each decision.
class RandomPolicy final : public KeeperPolicy {
 public:
  explicit RandomPolicy(int keepers) : actions_(NumActions(keepers)) {}
  std::string_view name() const override { return "random"; }
  int StartEpisode(std::span<const double>, Rng& rng) override { return Draw(rng); }
  int Step(double, std::span<const double>, Rng& rng) override { return Draw(rng); }
  void EndEpisode(double) override {}

 private:
  int Draw(Rng& rng) const { return static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(actions_))); }
  int actions_;
};

// Always HOLD-BALL, never passes.
class AlwaysHoldPolicy final : public KeeperPolicy {
 public:
  std::string_view name() const override { return "always-hold"; }
  int StartEpisode(std::span<const double>, Rng&) override { return 0; }
  int Step(double, std::span<const double>, Rng&) override { return 0; }
  void EndEpisode(double) override {}
};

// The paper's hand-coded behaviour: always the pass whose lane has the
// larger angle to the taker (the smallest angle to any taker, in the general
// form), ties to the nearer receiver.
class HandCodedPolicy final : public KeeperPolicy {
 public:
  HandCodedPolicy(int keepers, int takers) : layout_{keepers, takers} {}
  std::string_view name() const override { return "hand-coded"; }
  int StartEpisode(std::span<const double> state, Rng&) override { return Choose(state); }
  int Step(double, std::span<const double> state, Rng&) override { return Choose(state); }
  void EndEpisode(double) override {}
  int Choose(std::span<const double> state) const;

 private:
  StateLayout layout_;
};

// Any SMDP learner (rl/learner.h) as a keeper policy; the learner is owned
// by the caller, so it outlives episodes.
class LearnerPolicy final : public KeeperPolicy {
 public:
  explicit LearnerPolicy(rl::SmdpLearner& learner) : learner_(&learner) {}
  std::string_view name() const override { return learner_->kind(); }
  int StartEpisode(std::span<const double> state, Rng& rng) override { return learner_->StartEpisode(state, rng); }
  int Step(double reward_s, std::span<const double> state, Rng& rng) override {
    return learner_->Step(reward_s, state, rng);
  }
  void EndEpisode(double reward_s) override {
    if (learner_->in_episode()) learner_->EndEpisode(reward_s);
  }

 private:
  rl::SmdpLearner* learner_;
};

// The baselines by name, in output order: random, always-hold, hand-coded.
std::vector<std::string> BaselineNames();
// A fresh baseline policy for one keeper; an unknown name is an error naming the known ones.
Result<std::unique_ptr<KeeperPolicy>> MakeBaselinePolicy(std::string_view name, int keepers, int takers);

}  // namespace ka::keepaway
