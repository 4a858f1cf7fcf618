#include "rl/sarsa.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "rl/true_online_sarsa.h"

namespace ka::rl {

Status SarsaParams::Validate() const {
  if (!(alpha > 0 && alpha <= 1)) return Status::Error("sarsa.alpha must be in (0, 1]");
  if (!(epsilon >= 0 && epsilon <= 1)) return Status::Error("sarsa.epsilon must be in [0, 1]");
  if (!(lambda >= 0 && lambda <= 1)) return Status::Error("sarsa.lambda must be in [0, 1]");
  if (!(gamma > 0 && gamma <= 1)) return Status::Error("sarsa.gamma must be in (0, 1]");
  if (tilings < 1 || tilings > 1024) return Status::Error("sarsa.tilings must be in [1, 1024]");
  if (table_size < 0) return Status::Error("sarsa.table_size must be >= 0");
  if (!(min_trace >= 0 && min_trace < 1)) return Status::Error("sarsa.min_trace must be in [0, 1)");
  if (max_traces < 1) return Status::Error("sarsa.max_traces must be >= 1");
  if (!std::isfinite(initial_weight)) return Status::Error("sarsa.initial_weight must be finite");
  return Status::Ok();
}

void Describe(SarsaParams& p, ParamRegistry& r) {
  ParamRegistry::Scope scope(r, "sarsa");
  r.Add("alpha", &p.alpha, "1", "step size of Q(s,a); each active weight moves by alpha / active features",
        "paper IV-B", {0, 1});
  r.Add("epsilon", &p.epsilon, "1", "probability of a uniformly random action (epsilon-greedy)", "paper IV-B",
        {0, 1});
  r.Add("lambda", &p.lambda, "1", "eligibility trace decay", "paper IV-B", {0, 1});
  r.Add("gamma", &p.gamma, "1", "discount per second of SMDP time (per decision if not discount_per_second)",
        "paper IV-B (reward = time, undiscounted); keepaway-facts.md 1.3", {0, 1});
  r.Add("discount_per_second", &p.discount_per_second, "discount the bootstrap by gamma^duration_s (SMDP)",
        "ours");
  r.Add("tilings", &p.tilings, "1", "one-dimensional tilings per state variable", "paper IV-B", {1, 1024});
  r.Add("table_size", &p.table_size, "weights", "0: dense tile indices; > 0: hashed into this many weights",
        "ours (2D framework hashes into 2^20, keepaway-facts.md 1.7)", {0, 1 << 30});
  r.Add("min_trace", &p.min_trace, "1", "eligibility traces below this are dropped",
        "2D framework minimumTrace, keepaway-facts.md 1.8", {0, 1});
  r.Add("max_traces", &p.max_traces, "1", "most nonzero traces kept (the minimum rises when full)",
        "2D framework RL_MAX_NONZERO_TRACES, keepaway-facts.md 1.8", {1, 1 << 30});
  r.Add("initial_weight", &p.initial_weight, "s", "start value of every weight",
        "ours (2D framework 0; Bai's fork 0.5, keepaway-facts.md 1.8)");
}

TileCodedLearner::TileCodedLearner(const SarsaParams& params, TileCoder coder)
    : params_(params),
      coder_(std::move(coder)),
      step_(params.alpha / coder_.active_per_action()),
      w_(static_cast<std::size_t>(coder_.num_features()), params.initial_weight),
      traces_(coder_.num_features(), params.max_traces, params.min_trace),
      direct_(!coder_.hashed() && params.lambda == 0.0),
      runs_(static_cast<std::size_t>(coder_.runs_per_action() * coder_.num_actions())),
      q_(static_cast<std::size_t>(coder_.num_actions())),
      epsilon_(params.epsilon) {
  KA_CHECK(params.Validate().ok());
  KA_CHECK_MSG(params.max_traces >= 2 * coder_.active_per_action(), "max_traces below twice the active features");
  last_runs_.reserve(static_cast<std::size_t>(coder_.runs_per_action()));
}

void TileCodedLearner::SetEpsilon(double epsilon) {
  KA_CHECK(epsilon >= 0 && epsilon <= 1);
  epsilon_ = epsilon;
}

std::span<const int> TileCodedLearner::RunsOf(int action) const {
  const std::size_t per = static_cast<std::size_t>(coder_.runs_per_action());
  return std::span<const int>(runs_).subspan(static_cast<std::size_t>(action) * per, per);
}

double TileCodedLearner::Dot(std::span<const int> runs) const {
  const int len = coder_.run_length();
  const double* w = w_.data();
  if (len % 8 == 0) {
    // eight partial sums, combined pairwise: a fixed order the compiler keeps
    double a0 = 0, a1 = 0, a2 = 0, a3 = 0, a4 = 0, a5 = 0, a6 = 0, a7 = 0;
    for (int s : runs) {
      const double* p = w + s;
      for (int k = 0; k < len; k += 8) {
        a0 += p[k];
        a1 += p[k + 1];
        a2 += p[k + 2];
        a3 += p[k + 3];
        a4 += p[k + 4];
        a5 += p[k + 5];
        a6 += p[k + 6];
        a7 += p[k + 7];
      }
    }
    return ((a0 + a1) + (a2 + a3)) + ((a4 + a5) + (a6 + a7));
  }
  // short runs (hashing): four partial sums in feature order
  double acc[4] = {0, 0, 0, 0};
  int i = 0;
  ForEachFeature(runs, [&](int f) { acc[i++ & 3] += w[f]; });
  return (acc[0] + acc[1]) + (acc[2] + acc[3]);
}

void TileCodedLearner::AddAlongRuns(std::span<const int> runs, double c) {
  const int len = coder_.run_length();
  double* w = w_.data();
  for (int s : runs)
    for (int k = 0; k < len; ++k) w[s + k] += c;
}

double TileCodedLearner::Discount(double duration_s) const {
  if (params_.gamma == 1.0) return 1.0;
  return params_.discount_per_second ? std::pow(params_.gamma, duration_s) : params_.gamma;
}

void TileCodedLearner::Evaluate(std::span<const double> state) {
  coder_.ActiveRuns(state, runs_);
  for (int a = 0; a < num_actions(); ++a) q_[static_cast<std::size_t>(a)] = Dot(RunsOf(a));
}

void TileCodedLearner::ActionValues(std::span<const double> state, std::span<double> q) const {
  KA_CHECK(q.size() == static_cast<std::size_t>(num_actions()));
  const std::size_t per = static_cast<std::size_t>(coder_.runs_per_action());
  std::vector<int> runs(per * static_cast<std::size_t>(num_actions()));
  coder_.ActiveRuns(state, runs);
  for (int a = 0; a < num_actions(); ++a)
    q[static_cast<std::size_t>(a)] = Dot(std::span<const int>(runs).subspan(static_cast<std::size_t>(a) * per, per));
}

int TileCodedLearner::Select(Rng& rng) const {
  const int n = num_actions();
  // explore with probability epsilon
  if (rng.Uniform() < epsilon_) return static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(n)));
  // greedy: count the maxima, pick one of them uniformly
  double best = q_[0];
  int ties = 1;
  for (int a = 1; a < n; ++a) {
    const double v = q_[static_cast<std::size_t>(a)];
    if (v > best) {
      best = v;
      ties = 1;
    } else if (v == best) {
      ++ties;
    }
  }
  int pick = ties > 1 ? static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(ties))) : 0;
  for (int a = 0; a < n; ++a) {
    if (q_[static_cast<std::size_t>(a)] == best && pick-- == 0) return a;
  }
  KA_CHECK_MSG(false, "no greedy action (NaN action value)");
  return 0;
}

void TileCodedLearner::UpdateAlongTraces(double delta) {
  const double c = step_ * delta;
  for (int f : traces_.indices()) w_[static_cast<std::size_t>(f)] += c * traces_.Get(f);
}

void TileCodedLearner::Remember(int action) {
  const std::span<const int> r = RunsOf(action);
  last_runs_.assign(r.begin(), r.end());
  last_action_ = action;
  last_q_ = q_[static_cast<std::size_t>(action)];
}

LearnerData TileCodedLearner::Snapshot() const {
  LearnerData d;
  d.weights = w_;
  d.trace_index.assign(traces_.indices().begin(), traces_.indices().end());
  for (int f : traces_.indices()) d.trace_value.push_back(traces_.Get(f));
  d.min_trace = traces_.min_trace();
  d.learning = learning_;
  d.epsilon = epsilon_;
  d.in_episode = in_episode_;
  d.last_action = in_episode_ ? last_action_ : -1;
  if (in_episode_) d.last_runs = last_runs_;
  d.last_q = last_q_;
  d.q_old = q_old_;
  d.last_discount = last_discount_;
  d.episodes = episodes_;
  d.decisions = decisions_;
  return d;
}

Status TileCodedLearner::Restore(const LearnerData& d) {
  // check everything before touching the learner
  if (d.weights.size() != w_.size())
    return Status::Error("learner state has " + std::to_string(d.weights.size()) + " weights, the learner " +
                         std::to_string(w_.size()));
  for (double v : d.weights)
    if (!std::isfinite(v)) return Status::Error("learner state has a non-finite weight");
  if (!(d.epsilon >= 0 && d.epsilon <= 1)) return Status::Error("learner state has epsilon outside [0, 1]");
  if (d.episodes < 0 || d.decisions < 0) return Status::Error("learner state has negative counters");
  const std::size_t per = static_cast<std::size_t>(coder_.runs_per_action());
  if (d.in_episode) {
    if (d.last_action < 0 || d.last_action >= num_actions())
      return Status::Error("learner state has an action out of range");
    if (d.last_runs.size() != per) return Status::Error("learner state has the wrong number of feature runs");
    for (int s : d.last_runs)
      if (s < 0 || s > coder_.num_features() - coder_.run_length())
        return Status::Error("learner state has a feature out of range");
  } else if (!d.last_runs.empty() || !d.trace_index.empty()) {
    return Status::Error("learner state outside an episode carries traces");
  }
  if (!std::isfinite(d.last_q) || !std::isfinite(d.q_old) || !std::isfinite(d.last_discount))
    return Status::Error("learner state has a non-finite value");
  SparseTraces t(coder_.num_features(), params_.max_traces, params_.min_trace);
  if (!t.Restore(d.trace_index, d.trace_value, d.min_trace)) return Status::Error("learner state has bad traces");
  // commit
  w_ = d.weights;
  traces_ = std::move(t);
  learning_ = d.learning;
  epsilon_ = d.epsilon;
  in_episode_ = d.in_episode;
  last_action_ = d.last_action;
  last_runs_ = d.last_runs;
  last_q_ = d.last_q;
  q_old_ = d.q_old;
  last_discount_ = d.last_discount;
  episodes_ = d.episodes;
  decisions_ = d.decisions;
  return Status::Ok();
}

void SarsaLambda::ReplaceTraces(int action) {
  // other actions' features of this state lose their traces (keepaway 2D)
  if (traces_.size() > 0) {
    for (int b = 0; b < num_actions(); ++b) {
      if (b == action) continue;
      ForEachFeature(RunsOf(b), [&](int f) { traces_.Remove(f); });
    }
  }
  // the chosen action's features get trace 1 (replacing traces)
  ForEachFeature(RunsOf(action), [&](int f) { traces_.Set(f, 1.0); });
}

int SarsaLambda::DoStart(std::span<const double> state, Rng& rng) {
  // fresh traces, then the first decision
  traces_.Clear();
  Evaluate(state);
  const int a = Select(rng);
  if (learning_ && !direct_) ReplaceTraces(a);
  Remember(a);
  in_episode_ = true;
  ++decisions_;
  return a;
}

int SarsaLambda::DoStep(double reward, double duration_s, std::span<const double> state, Rng& rng) {
  // the new decision, then the TD error of the previous one
  Evaluate(state);
  const int a = Select(rng);
  const double discount = Discount(duration_s);
  if (learning_) {
    const double delta = reward - last_q_ + discount * q_[static_cast<std::size_t>(a)];
    if (direct_) {
      AddAlongRuns(last_runs_, step_ * delta);
    } else {
      // w += step delta e, and e *= gamma^tau lambda, in one pass
      const double c = step_ * delta;
      traces_.VisitAndScale(discount * params_.lambda,
                            [&](int f, double e) { w_[static_cast<std::size_t>(f)] += c * e; });
      ReplaceTraces(a);
    }
    // the next TD error needs Q(s', a') under the new weights
    q_[static_cast<std::size_t>(a)] = Dot(RunsOf(a));
  }
  Remember(a);
  ++decisions_;
  return a;
}

void SarsaLambda::DoEnd(double reward) {
  // terminal: no bootstrap
  if (learning_) {
    if (direct_) {
      AddAlongRuns(last_runs_, step_ * (reward - last_q_));
    } else {
      UpdateAlongTraces(reward - last_q_);
    }
  }
  traces_.Clear();
  last_runs_.clear();
  in_episode_ = false;
  ++episodes_;
}

namespace {
constexpr std::array<std::string_view, 2> kKinds = {SarsaLambda::kKind, TrueOnlineSarsaLambda::kKind};
}  // namespace

std::span<const std::string_view> LearnerKinds() { return kKinds; }

Result<std::unique_ptr<TileCodedLearner>> MakeLearner(std::string_view kind, const SarsaParams& params,
                                                      std::vector<TileVariable> vars, int num_actions) {
  KA_RETURN_IF_ERROR(params.Validate());
  TileCoderConfig c{.vars = std::move(vars),
                    .num_tilings = params.tilings,
                    .num_actions = num_actions,
                    .table_size = params.table_size};
  Result<TileCoder> coder = TileCoder::Create(std::move(c));
  if (!coder.ok()) return coder.status();
  if (params.max_traces < 2 * coder->active_per_action())
    return Status::Error("sarsa.max_traces must be at least " + std::to_string(2 * coder->active_per_action()) +
                         " (twice the active features)");
  if (kind == SarsaLambda::kKind) return std::unique_ptr<TileCodedLearner>(new SarsaLambda(params, std::move(*coder)));
  if (kind == TrueOnlineSarsaLambda::kKind)
    return std::unique_ptr<TileCodedLearner>(new TrueOnlineSarsaLambda(params, std::move(*coder)));
  return Status::Error("unknown learner '" + std::string(kind) + "' (sarsa, true-online-sarsa)");
}

}  // namespace ka::rl
