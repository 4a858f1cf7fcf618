// Small SMDPs with known action values, shared by the rl tests and
// benchmarks. Their rewards are step durations in seconds, as in keepaway.
#pragma once

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "core/rng.h"
#include "core/status.h"
#include "rl/learner.h"
#include "rl/sarsa.h"
#include "rl/tile_coder.h"

namespace ka::rl::testing {

// A chain of states 0..n-1 entered at 0; every action moves from state i to
// i + 1 after a duration uniform in [0.5, 1.5] x mean[i] (or exactly mean[i]
// when deterministic), and leaving the last state ends the episode. With
// gamma = 1 the value of state i is the sum of mean[j] for j >= i. The state
// is one variable, x = i, coded with width 1 so states share no tiles.
struct Chain {
  std::vector<double> mean_s;
  bool deterministic = false;

  int size() const { return static_cast<int>(mean_s.size()); }
  double Value(int i) const {
    double v = 0;
    for (int j = i; j < size(); ++j) v += mean_s[static_cast<std::size_t>(j)];
    return v;
  }
  double Duration(int i, Rng& rng) const {
    const double m = mean_s[static_cast<std::size_t>(i)];
    return deterministic ? m : m * rng.Uniform(0.5, 1.5);
  }
  std::vector<TileVariable> Vars() const { return {{.width = 1.0, .lo = 0.0, .hi = static_cast<double>(size())}}; }

  // One episode; returns its length in seconds.
  double RunEpisode(SmdpLearner& learner, Rng& learner_rng, Rng& env_rng) const {
    double state[1] = {0.0};
    double total = 0;
    learner.StartEpisode(state, learner_rng);
    for (int i = 0; i < size(); ++i) {
      const double d = Duration(i, env_rng);
      total += d;
      if (i + 1 == size()) {
        learner.EndEpisode(d);
      } else {
        state[0] = i + 1;
        learner.Step(d, state, learner_rng);
      }
    }
    return total;
  }
};

// A two-step choice with three actions. In state 0 (x = 0): action 0 goes on
// to state 1 after 0.2 s; action 1 ends the episode after 1.0 s; action 2
// after 0.5 s. In state 1 (x = 1) every action ends the episode after a
// duration uniform in [1, 2] s. So Q(0, .) = {1.7, 1.0, 0.5}, Q(1, .) = 1.5,
// and the best first action (0) is only found by bootstrapping.
struct Choice {
  static constexpr double kQ0[3] = {1.7, 1.0, 0.5};
  static constexpr double kQ1 = 1.5;
  static std::vector<TileVariable> Vars() { return {{.width = 1.0, .lo = 0.0, .hi = 2.0}}; }

  static double RunEpisode(SmdpLearner& learner, Rng& learner_rng, Rng& env_rng) {
    double state[1] = {0.0};
    const int a = learner.StartEpisode(state, learner_rng);
    if (a == 1) {
      learner.EndEpisode(1.0);
      return 1.0;
    }
    if (a == 2) {
      learner.EndEpisode(0.5);
      return 0.5;
    }
    state[0] = 1.0;
    learner.Step(0.2, state, learner_rng);
    const double d = env_rng.Uniform(1.0, 2.0);
    learner.EndEpisode(d);
    return 0.2 + d;
  }
};

// A keepaway-sized state: 15 variables in [0, 10) coded with widths between
// 0.5 and 3, and a random walk through it.
inline std::vector<TileVariable> KeepawaySizedVars() {
  std::vector<TileVariable> v;
  for (int i = 0; i < 15; ++i) v.push_back({.width = 0.5 + 0.25 * (i % 11), .lo = 0.0, .hi = 10.0});
  return v;
}
inline void RandomState(Rng& rng, std::span<double> s) {
  for (double& x : s) x = rng.Uniform(0.0, 10.0);
}

// A learner of `kind` ("sarsa", "true-online-sarsa") over `vars`; a kind or
// layout the factory refuses stops the test binary.
inline std::unique_ptr<TileCodedLearner> MakeTestLearner(std::string_view kind, const SarsaParams& p,
                                                         std::vector<TileVariable> vars = KeepawaySizedVars(),
                                                         int actions = 3) {
  auto l = MakeLearner(kind, p, std::move(vars), actions);
  KA_CHECK_MSG(l.ok(), l.status().message().c_str());
  return std::move(*l);
}

}  // namespace ka::rl::testing
