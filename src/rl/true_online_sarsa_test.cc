#include "rl/true_online_sarsa.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "rl/test_smdps.h"

namespace ka::rl {
namespace {

// Episodes of random states and durations, the same for every learner.
template <class OnStep>
void RandomEpisodes(SmdpLearner& l, std::uint64_t seed, int episodes, OnStep&& on_step) {
  Rng lrng = Rng(seed).Split(1), erng = Rng(seed).Split(2);
  std::vector<double> s(15);
  for (int ep = 0; ep < episodes; ++ep) {
    testing::RandomState(erng, s);
    int a = l.StartEpisode(s, lrng);
    on_step(-1.0, s, a);
    const int steps = 1 + static_cast<int>(erng.UniformInt(8));
    for (int k = 0; k < steps; ++k) {
      const double r = erng.Uniform(0.2, 2.0);
      testing::RandomState(erng, s);
      a = l.Step(r, s, lrng);
      on_step(r, s, a);
    }
    const double r = erng.Uniform(0.2, 2.0);
    l.EndEpisode(r);
    on_step(r, {}, -1);
  }
}

class TrueOnlineReference : public ::testing::TestWithParam<double> {};

TEST_P(TrueOnlineReference, MatchesADenseReferenceImplementation) {
  // dense vectors, the update as printed in Sutton & Barto 12.8, gamma < 1
  const SarsaParams p{.epsilon = 0.2, .lambda = GetParam(), .gamma = 0.9, .min_trace = 0.0, .max_traces = 1 << 20};
  auto l = testing::MakeTestLearner("true-online-sarsa", p);
  const TileCoder& c = l->coder();
  const std::size_t nf = static_cast<std::size_t>(c.num_features()), m = static_cast<std::size_t>(c.active_per_action());
  const double alpha = p.alpha / static_cast<double>(m);
  std::vector<double> w(nf, 0.0), z(nf, 0.0), x(nf, 0.0), xn(nf, 0.0);
  std::vector<int> f(m);
  double q_old = 0, g_prev = 0;
  auto dot = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (std::size_t i = 0; i < nf; ++i) s += a[i] * b[i];
    return s;
  };
  RandomEpisodes(*l, 31, 25, [&](double r, std::span<const double> s, int a) {
    if (r < 0) {
      // episode start: z = 0, Q_old = 0, x = x(s, a)
      std::fill(z.begin(), z.end(), 0.0);
      std::fill(x.begin(), x.end(), 0.0);
      c.ActiveFeatures(s, a, f);
      for (int i : f) x[static_cast<std::size_t>(i)] += 1.0;
      q_old = 0;
      return;
    }
    std::fill(xn.begin(), xn.end(), 0.0);
    if (a >= 0) {
      c.ActiveFeatures(s, a, f);
      for (int i : f) xn[static_cast<std::size_t>(i)] += 1.0;
    }
    const double g = a >= 0 ? std::pow(p.gamma, r) : 1.0;
    const double q = dot(w, x), qn = dot(w, xn);
    const double delta = r + g * qn - q;
    const double zx = dot(z, x);
    for (std::size_t i = 0; i < nf; ++i) z[i] = g_prev * p.lambda * z[i] + (1 - alpha * g_prev * p.lambda * zx) * x[i];
    for (std::size_t i = 0; i < nf; ++i) w[i] += alpha * (delta + q - q_old) * z[i] - alpha * (q - q_old) * x[i];
    q_old = qn;
    g_prev = g;
    x = xn;
  });
  double max_diff = 0, max_w = 0;
  for (std::size_t i = 0; i < nf; ++i) {
    max_diff = std::max(max_diff, std::fabs(w[i] - l->weights()[i]));
    max_w = std::max(max_w, std::fabs(w[i]));
  }
  EXPECT_GT(max_w, 1e-3);
  EXPECT_LT(max_diff, 1e-10);
}

// lambda 0 takes the trace-free path, 0.8 the dutch traces
INSTANTIATE_TEST_SUITE_P(Rl, TrueOnlineReference, ::testing::Values(0.0, 0.8));

TEST(TrueOnlineSarsa, WithLambdaZeroItIsSarsaZero) {
  const SarsaParams p{.epsilon = 0.1, .lambda = 0.0};
  auto tos = testing::MakeTestLearner("true-online-sarsa", p);
  auto sarsa = testing::MakeTestLearner("sarsa", p);
  std::vector<int> actions_tos, actions_sarsa;
  RandomEpisodes(*tos, 5, 200, [&](double, std::span<const double>, int a) { actions_tos.push_back(a); });
  RandomEpisodes(*sarsa, 5, 200, [&](double, std::span<const double>, int a) { actions_sarsa.push_back(a); });
  EXPECT_EQ(actions_tos, actions_sarsa);
  double max_diff = 0;
  for (std::size_t i = 0; i < tos->weights().size(); ++i)
    max_diff = std::max(max_diff, std::fabs(tos->weights()[i] - sarsa->weights()[i]));
  EXPECT_LT(max_diff, 1e-12);
}

TEST(TrueOnlineSarsa, DiffersFromReplacingTracesWhenLambdaIsPositive) {
  const SarsaParams p{.epsilon = 0.1, .lambda = 0.9};
  auto tos = testing::MakeTestLearner("true-online-sarsa", p);
  auto sarsa = testing::MakeTestLearner("sarsa", p);
  auto none = [](double, std::span<const double>, int) {};
  RandomEpisodes(*tos, 5, 50, none);
  RandomEpisodes(*sarsa, 5, 50, none);
  double max_diff = 0;
  for (std::size_t i = 0; i < tos->weights().size(); ++i)
    max_diff = std::max(max_diff, std::fabs(tos->weights()[i] - sarsa->weights()[i]));
  EXPECT_GT(max_diff, 1e-6);
}

}  // namespace
}  // namespace ka::rl
