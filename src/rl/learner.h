// The SMDP learner interface, in the shape of the keepaway framework's
// SMDPAgent (startEpisode / step / endEpisode, keepaway-facts.md 1.3) and
// RL-Glue's agent_start / agent_step / agent_end, with modern types.
//
// A decision is taken in a state; the next call reports what the previous
// decision earned. In keepaway the reward is the time since the deciding
// keeper's previous decision, so with gamma = 1 an action value is the
// expected remaining episode time. Randomness (exploration, tie-breaking)
// comes only from the Rng the caller passes, so a run is reproducible from
// the caller's streams and a checkpoint stores them beside the learner.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "core/rng.h"
#include "core/status.h"

namespace ka::rl {

class SmdpLearner {
 public:
  virtual ~SmdpLearner() = default;

  // First decision of an episode in `state`; returns the action in
  // [0, num_actions()). An unfinished previous episode is abandoned without a
  // terminal update (its traces are cleared).
  int StartEpisode(std::span<const double> state, Rng& rng) {
    KA_CHECK(state.size() == static_cast<std::size_t>(num_vars()));
    return DoStart(state, rng);
  }
  // A later decision: `reward_s` is what the previous decision earned and
  // also its duration in seconds (keepaway: time since that decision), so
  // the bootstrap is discounted by gamma^reward_s. Needs a started episode.
  int Step(double reward_s, std::span<const double> state, Rng& rng) { return Step(reward_s, reward_s, state, rng); }
  // The general SMDP step: reward (already discounted within the step by the
  // caller if gamma < 1) and the step's duration in seconds.
  int Step(double reward, double duration_s, std::span<const double> state, Rng& rng) {
    KA_CHECK(state.size() == static_cast<std::size_t>(num_vars()));
    KA_CHECK_MSG(in_episode(), "Step without StartEpisode");
    return DoStep(reward, duration_s, state, rng);
  }
  // The episode ended `reward` after the last decision: the terminal update
  // (no bootstrap). Needs a started episode.
  void EndEpisode(double reward) {
    KA_CHECK_MSG(in_episode(), "EndEpisode without StartEpisode");
    DoEnd(reward);
  }

  // Learning off: decisions only, no weight or trace changes.
  virtual void SetLearning(bool on) = 0;
  virtual bool learning() const = 0;
  // Exploration probability of epsilon-greedy selection; 0 is greedy.
  virtual void SetEpsilon(double epsilon) = 0;
  virtual double epsilon() const = 0;

  virtual int num_actions() const = 0;
  virtual int num_vars() const = 0;
  virtual bool in_episode() const = 0;
  // The current estimate Q(state, a) for every action (q.size() == num_actions());
  // for inspection and reports (it may allocate), not for the decision loop.
  virtual void ActionValues(std::span<const double> state, std::span<double> q) const = 0;
  // The algorithm's name, as the factory and the file formats spell it.
  virtual std::string_view kind() const = 0;
  // Counters: finished episodes and decisions taken (StartEpisode and Step).
  virtual std::int64_t episodes() const = 0;
  virtual std::int64_t decisions() const = 0;

 protected:
  virtual int DoStart(std::span<const double> state, Rng& rng) = 0;
  virtual int DoStep(double reward, double duration_s, std::span<const double> state, Rng& rng) = 0;
  virtual void DoEnd(double reward) = 0;
};

// Turns decision times into SMDP rewards for one learner: the reward of a
// decision is the simulated time until the same learner's next decision or
// the episode's end (paper Section IV-B: "the time since the last action was
// selected"). Give each keeper its own learner and clock; only the keeper
// that decides calls Decide, so only it learns from that step.
class SmdpClock {
 public:
  explicit SmdpClock(SmdpLearner& learner) : learner_(&learner) {}

  // A decision at simulated time `time_s` (non-decreasing within an episode).
  int Decide(double time_s, std::span<const double> state, Rng& rng) {
    int a;
    if (!learner_->in_episode()) {
      a = learner_->StartEpisode(state, rng);
    } else {
      KA_CHECK(time_s >= last_s_);
      a = learner_->Step(time_s - last_s_, state, rng);
    }
    last_s_ = time_s;
    return a;
  }
  // The episode ended at `time_s`: the terminal update if this learner
  // decided in the episode, nothing otherwise.
  void EndEpisode(double time_s) {
    if (!learner_->in_episode()) return;
    KA_CHECK(time_s >= last_s_);
    learner_->EndEpisode(time_s - last_s_);
  }
  // Time of the last decision, for checkpoints.
  double last_decision_s() const { return last_s_; }
  void set_last_decision_s(double t) { last_s_ = t; }

 private:
  SmdpLearner* learner_;
  double last_s_ = 0.0;
};

}  // namespace ka::rl
