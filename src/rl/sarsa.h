// SMDP Sarsa(lambda) over tile coding, as the paper uses it (Section IV-A/B:
// epsilon-greedy selection, replacing eligibility traces, alpha 0.125,
// epsilon 0.01, lambda 0, 32 tilings per variable) and as the 2D keepaway
// framework releases it (keepaway-facts.md 1.7, 1.8).
//
// Q(s, a) = sum of the weights of the active_per_action() tiles of (s, a).
// The step size is normalised by the active features: each active weight
// moves by (alpha / active_per_action()) * delta * trace, so a full trace
// moves Q(s, a) itself by alpha * delta (keepaway-facts.md 1.8: alpha / 416
// for 13 variables; here alpha / 480 for 15). docs/learning.md has the
// equations.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "core/params.h"
#include "core/status.h"
#include "rl/learner.h"
#include "rl/tile_coder.h"
#include "rl/traces.h"

namespace ka::rl {

struct SarsaParams {
  double alpha = 0.125;      // 1, step size of Q(s,a) per update; per weight alpha / active features. Paper IV-B
  double epsilon = 0.01;     // 1, probability of a uniformly random action. Paper IV-B
  double lambda = 0.0;       // 1, trace decay. Paper IV-B ("lambda is set to 0")
  double gamma = 1.0;        // 1 per second of SMDP time (or per decision); 1 = undiscounted episode time. Paper IV-B, keepaway-facts.md 1.3
  bool discount_per_second = true;  // gamma^duration_s per decision (SMDP); false: gamma once per decision. Ours
  int tilings = 32;          // 1, one-dimensional tilings per state variable. Paper IV-B
  int table_size = 0;        // weights; 0 = dense tile indices, > 0 = hashed into this many. 2D framework hashes into 2^20 (keepaway-facts.md 1.7)
  double min_trace = 0.01;   // 1, traces below this are dropped. 2D framework minimumTrace (keepaway-facts.md 1.8)
  int max_traces = 100000;   // 1, most nonzero traces kept. 2D framework RL_MAX_NONZERO_TRACES (keepaway-facts.md 1.8)
  double initial_weight = 0.0;  // s, start value of every weight (Q starts at active features x this). Ours (2D framework 0; Bai's fork 0.5)
  Status Validate() const;
};
// Registers the fields under "sarsa.".
void Describe(SarsaParams& p, ParamRegistry& r);

// Everything a learner changes while it runs; copying it is a snapshot and
// restoring it continues the run bit for bit.
struct LearnerData {
  std::vector<double> weights;
  std::vector<int> trace_index;     // nonzero traces, in list order
  std::vector<double> trace_value;  // their values
  double min_trace = 0.0;           // current minimum (raised when the list overflowed)
  bool learning = true;
  double epsilon = 0.0;
  bool in_episode = false;
  int last_action = -1;
  std::vector<int> last_runs;       // active feature runs of the last decision (empty outside an episode)
  double last_q = 0.0;              // Sarsa: Q of the last decision
  double q_old = 0.0;               // true online Sarsa: Q_old
  double last_discount = 0.0;       // true online Sarsa: discount of the last transition
  std::int64_t episodes = 0;
  std::int64_t decisions = 0;
};

// The linear, tile-coded machinery both Sarsa variants share: the coder,
// weights, sparse traces, epsilon-greedy selection.
class TileCodedLearner : public SmdpLearner {
 public:
  TileCodedLearner(const SarsaParams& params, TileCoder coder);

  void SetLearning(bool on) override { learning_ = on; }
  bool learning() const override { return learning_; }
  void SetEpsilon(double epsilon) override;
  double epsilon() const override { return epsilon_; }
  int num_actions() const override { return coder_.num_actions(); }
  int num_vars() const override { return coder_.num_vars(); }
  bool in_episode() const override { return in_episode_; }
  void ActionValues(std::span<const double> state, std::span<double> q) const override;
  std::int64_t episodes() const override { return episodes_; }
  std::int64_t decisions() const override { return decisions_; }

  const TileCoder& coder() const { return coder_; }
  const SarsaParams& params() const { return params_; }
  std::span<const double> weights() const { return w_; }
  const SparseTraces& traces() const { return traces_; }
  // Per-weight step size alpha / active_per_action().
  double step_size() const { return step_; }

  LearnerData Snapshot() const;
  // Refuses data that does not fit this learner (sizes, ranges), naming why.
  Status Restore(const LearnerData& d);

 protected:
  // Feature runs and action values of `state` into runs_ and q_.
  void Evaluate(std::span<const double> state);
  // Epsilon-greedy on q_, ties broken uniformly through the Rng. Draws one
  // uniform for the exploration test, then one integer if exploring or tied.
  int Select(Rng& rng) const;
  // The feature runs (TileCoder::ActiveRuns) of `action` in the current state.
  std::span<const int> RunsOf(int action) const;
  // Sum of the weights of the features in `runs`, in a fixed order (eight
  // interleaved partial sums when the runs allow it: same bits every run).
  double Dot(std::span<const int> runs) const;
  // Calls fn(feature) for every feature of `runs`.
  template <class Fn>
  void ForEachFeature(std::span<const int> runs, Fn&& fn) const {
    const int len = coder_.run_length();
    for (int s : runs)
      for (int k = 0; k < len; ++k) fn(s + k);
  }
  // w += c over the features of `runs` (the trace-free path).
  void AddAlongRuns(std::span<const int> runs, double c);
  double Discount(double duration_s) const;
  // w += step * delta * trace over the nonzero traces.
  void UpdateAlongTraces(double delta);
  // Remembers the decision's feature runs and value.
  void Remember(int action);

  SarsaParams params_;
  TileCoder coder_;
  double step_;
  std::vector<double> w_;
  SparseTraces traces_;
  // lambda = 0 with dense coding: a decision's traces are exactly its own
  // features at 1 (no duplicates), so updates go along them directly
  bool direct_;
  std::vector<int> runs_;   // all actions' feature runs of the current state, action-major
  std::vector<double> q_;   // action values of the current state
  std::vector<int> last_runs_;
  bool learning_ = true;
  double epsilon_;
  bool in_episode_ = false;
  int last_action_ = -1;
  double last_q_ = 0.0;
  double q_old_ = 0.0;
  double last_discount_ = 0.0;
  std::int64_t episodes_ = 0;
  std::int64_t decisions_ = 0;
};

// SMDP Sarsa(lambda) with replacing traces, in the 2D framework's order:
// delta = r - Q(s,a) + gamma^tau Q(s',a'); w += step * delta * e; recompute
// Q(s',a'); e *= gamma^tau lambda; clear the traces of the other actions'
// features of s'; set those of (s',a') to 1. Terminal: delta = r - Q(s,a).
class SarsaLambda : public TileCodedLearner {
 public:
  static constexpr std::string_view kKind = "sarsa";
  SarsaLambda(const SarsaParams& params, TileCoder coder) : TileCodedLearner(params, std::move(coder)) {}
  std::string_view kind() const override { return kKind; }

 protected:
  int DoStart(std::span<const double> state, Rng& rng) override;
  int DoStep(double reward, double duration_s, std::span<const double> state, Rng& rng) override;
  void DoEnd(double reward) override;

 private:
  void ReplaceTraces(int action);
};

// The learners by name: "sarsa" (SarsaLambda) or "true-online-sarsa"
// (TrueOnlineSarsaLambda). Bad parameters or an unknown name: a Status.
Result<std::unique_ptr<TileCodedLearner>> MakeLearner(std::string_view kind, const SarsaParams& params,
                                                      std::vector<TileVariable> vars, int num_actions);
// The names MakeLearner accepts.
std::span<const std::string_view> LearnerKinds();

}  // namespace ka::rl
