#include "rl/sarsa.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "core/params.h"
#include "rl/test_smdps.h"
#include "rl/true_online_sarsa.h"

namespace ka::rl {
namespace {

double Q(const SmdpLearner& l, double x, int a) {
  std::vector<double> q(static_cast<std::size_t>(l.num_actions()));
  const double s[1] = {x};
  l.ActionValues(s, q);
  return q[static_cast<std::size_t>(a)];
}

// Runs `episodes` of the chain and returns Q(i, 0) averaged over the last
// `average_last` episodes, state by state.
std::vector<double> LearnChain(SmdpLearner& l, const testing::Chain& chain, int episodes, int average_last,
                               std::uint64_t seed) {
  Rng lrng = Rng(seed).Split(1), erng = Rng(seed).Split(2);
  std::vector<double> avg(static_cast<std::size_t>(chain.size()), 0.0);
  for (int e = 0; e < episodes; ++e) {
    chain.RunEpisode(l, lrng, erng);
    if (e >= episodes - average_last)
      for (int i = 0; i < chain.size(); ++i) avg[static_cast<std::size_t>(i)] += Q(l, i, 0) / average_last;
  }
  return avg;
}

TEST(SarsaParams, DefaultsAreThePapersAndKeysAreRegistered) {
  SarsaParams p;
  EXPECT_TRUE(p.Validate().ok());
  EXPECT_EQ(p.alpha, 0.125);
  EXPECT_EQ(p.epsilon, 0.01);
  EXPECT_EQ(p.lambda, 0.0);
  EXPECT_EQ(p.gamma, 1.0);
  EXPECT_EQ(p.tilings, 32);
  ParamRegistry r;
  Describe(p, r);
  for (const char* k : {"sarsa.alpha", "sarsa.epsilon", "sarsa.lambda", "sarsa.gamma", "sarsa.tilings",
                        "sarsa.table_size", "sarsa.min_trace", "sarsa.max_traces"}) {
    const ParamInfo* info = r.Find(k);
    ASSERT_NE(info, nullptr) << k;
    EXPECT_FALSE(info->source.empty()) << k;
  }
  ASSERT_TRUE(r.Set("sarsa.lambda", "0.9").ok());
  EXPECT_EQ(p.lambda, 0.9);
  EXPECT_FALSE(r.Set("sarsa.epsilon", "1.5").ok());
  SarsaParams bad;
  bad.alpha = 0;
  EXPECT_FALSE(bad.Validate().ok());
  EXPECT_FALSE(MakeLearner("sarsa", bad, testing::Chain{{1.0}}.Vars(), 3).ok());
  EXPECT_FALSE(MakeLearner("q-learning", SarsaParams{}, testing::Chain{{1.0}}.Vars(), 3).ok());
}

TEST(Sarsa, AlphaIsNormalisedByTheActiveFeatures) {
  // 15 variables x 32 tilings: one update moves Q(s, a) by alpha * delta
  SarsaParams p{.epsilon = 0.0};
  auto l = testing::MakeTestLearner("sarsa", p, testing::KeepawaySizedVars());
  EXPECT_DOUBLE_EQ(l->step_size(), 0.125 / 480);
  Rng rng(1);
  std::vector<double> s(15);
  testing::RandomState(rng, s);
  const int a = l->StartEpisode(s, rng);
  l->EndEpisode(4.0);
  std::vector<double> q(3);
  l->ActionValues(s, q);
  EXPECT_NEAR(q[static_cast<std::size_t>(a)], 0.125 * 4.0, 1e-12);
  for (int b = 0; b < 3; ++b)
    if (b != a) {
      EXPECT_EQ(q[static_cast<std::size_t>(b)], 0.0);
    }
}

class BothLearners : public ::testing::TestWithParam<std::string_view> {};

TEST_P(BothLearners, ChainConvergesToTheExpectedRemainingTime) {
  const testing::Chain chain{{0.2, 1.0, 0.5, 2.0}};
  for (int table_size : {0, 4096}) {
    for (double lambda : {0.0, 0.5, 0.9}) {
      auto l = testing::MakeTestLearner(GetParam(), SarsaParams{.alpha = 0.1, .epsilon = 0.1, .lambda = lambda, .table_size = table_size},
                    chain.Vars(), 1);
      const std::vector<double> q = LearnChain(*l, chain, 4000, 2000, 42);
      for (int i = 0; i < chain.size(); ++i)
        EXPECT_NEAR(q[static_cast<std::size_t>(i)], chain.Value(i), 0.08)
            << "lambda " << lambda << " table " << table_size << " state " << i;
    }
  }
}

TEST_P(BothLearners, DiscountedChainConvergesToTheSmdpValues) {
  // gamma per second: Q(i) = d_i + gamma^d_i Q(i + 1)
  const testing::Chain chain{{0.5, 2.0, 1.0}, /*deterministic=*/true};
  const double g = 0.8;
  auto l = testing::MakeTestLearner(GetParam(), SarsaParams{.alpha = 0.5, .epsilon = 0.0, .lambda = 0.5, .gamma = g}, chain.Vars(), 1);
  LearnChain(*l, chain, 300, 1, 3);
  const double v2 = 1.0, v1 = 2.0 + std::pow(g, 2.0) * v2, v0 = 0.5 + std::pow(g, 0.5) * v1;
  EXPECT_NEAR(Q(*l, 0, 0), v0, 1e-6);
  EXPECT_NEAR(Q(*l, 1, 0), v1, 1e-6);
  EXPECT_NEAR(Q(*l, 2, 0), v2, 1e-6);
}

TEST_P(BothLearners, FindsTheBetterActionOfATwoStepChoice) {
  auto l = testing::MakeTestLearner(GetParam(), SarsaParams{.alpha = 0.05, .epsilon = 0.2}, testing::Choice::Vars());
  Rng lrng(5), erng(6);
  std::vector<double> avg(3, 0.0);
  const int n = 20000, last = 5000;
  for (int e = 0; e < n; ++e) {
    testing::Choice::RunEpisode(*l, lrng, erng);
    if (e >= n - last)
      for (int a = 0; a < 3; ++a) avg[static_cast<std::size_t>(a)] += Q(*l, 0, a) / last;
  }
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(avg[static_cast<std::size_t>(a)], testing::Choice::kQ0[a], 0.05) << a;
  EXPECT_NEAR(Q(*l, 1, 0), testing::Choice::kQ1, 0.1);
  // the greedy policy takes action 0
  l->SetEpsilon(0.0);
  l->SetLearning(false);
  const double s0[1] = {0.0};
  EXPECT_EQ(l->StartEpisode(s0, lrng), 0);
}

TEST_P(BothLearners, EpsilonGreedyFrequencies) {
  // teach action 1 to be best in state 0 (single-step episodes)
  auto l = testing::MakeTestLearner(GetParam(), SarsaParams{.epsilon = 1.0}, testing::Choice::Vars());
  Rng rng(8);
  const double s0[1] = {0.0};
  for (int e = 0; e < 300; ++e) {
    const int a = l->StartEpisode(s0, rng);
    l->EndEpisode(a == 1 ? 2.0 : 1.0);
  }
  l->SetLearning(false);
  l->SetEpsilon(0.3);
  std::vector<int> count(3, 0);
  const int n = 60000;
  for (int i = 0; i < n; ++i) ++count[static_cast<std::size_t>(l->StartEpisode(s0, rng))];
  // best: 1 - eps + eps / 3 = 0.8; the others eps / 3 = 0.1 (sd 0.0012)
  EXPECT_NEAR(count[1] / double(n), 0.8, 0.0075);
  EXPECT_NEAR(count[0] / double(n), 0.1, 0.0075);
  EXPECT_NEAR(count[2] / double(n), 0.1, 0.0075);
}

TEST_P(BothLearners, GreedyTiesAreBrokenUniformly) {
  auto l = testing::MakeTestLearner(GetParam(), SarsaParams{.epsilon = 0.0}, testing::Choice::Vars());
  l->SetLearning(false);
  Rng rng(2);
  const double s0[1] = {0.0};
  std::vector<int> count(3, 0);
  const int n = 30000;
  for (int i = 0; i < n; ++i) ++count[static_cast<std::size_t>(l->StartEpisode(s0, rng))];
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(count[static_cast<std::size_t>(a)] / double(n), 1.0 / 3, 0.012) << a;
}

TEST_P(BothLearners, LearningOffLeavesTheWeightsAlone) {
  auto l = testing::MakeTestLearner(GetParam(), SarsaParams{.lambda = 0.7}, testing::KeepawaySizedVars());
  Rng rng(12);
  std::vector<double> s(15);
  testing::RandomState(rng, s);
  l->StartEpisode(s, rng);
  testing::RandomState(rng, s);
  l->Step(0.2, s, rng);
  const std::vector<double> before(l->weights().begin(), l->weights().end());
  l->SetLearning(false);
  for (int i = 0; i < 50; ++i) {
    testing::RandomState(rng, s);
    l->Step(0.2, s, rng);
  }
  l->EndEpisode(1.0);
  EXPECT_TRUE(std::equal(before.begin(), before.end(), l->weights().begin()));
  EXPECT_EQ(l->episodes(), 1);
  EXPECT_EQ(l->decisions(), 52);
}

TEST_P(BothLearners, SameSeedSameBitsOtherSeedOtherWeights) {
  auto run = [&](std::uint64_t seed) {
    auto l = testing::MakeTestLearner(GetParam(), SarsaParams{.epsilon = 0.1, .lambda = 0.5}, testing::KeepawaySizedVars());
    Rng lrng = Rng(seed).Split(1), erng = Rng(seed).Split(2);
    std::vector<double> s(15);
    for (int e = 0; e < 100; ++e) {
      testing::RandomState(erng, s);
      l->StartEpisode(s, lrng);
      const int steps = 1 + static_cast<int>(erng.UniformInt(10));
      for (int k = 0; k < steps; ++k) {
        testing::RandomState(erng, s);
        l->Step(erng.Uniform(0.2, 2.0), s, lrng);
      }
      l->EndEpisode(erng.Uniform(0.2, 2.0));
    }
    return std::vector<double>(l->weights().begin(), l->weights().end());
  };
  const std::vector<double> a = run(77), b = run(77), c = run(78);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(a, c);
}

INSTANTIATE_TEST_SUITE_P(Rl, BothLearners, ::testing::Values(SarsaLambda::kKind, TrueOnlineSarsaLambda::kKind),
                         [](const auto& info) { return info.param == SarsaLambda::kKind ? "Sarsa" : "TrueOnline"; });

// Dense, textbook Sarsa(lambda) with replacing traces on the coder's
// features, for comparison with the sparse learner.
class SarsaReference : public ::testing::TestWithParam<double> {};

TEST_P(SarsaReference, MatchesADenseReferenceImplementation) {
  const SarsaParams p{.epsilon = 0.2, .lambda = GetParam(), .min_trace = 0.0, .max_traces = 1 << 20};
  auto l = testing::MakeTestLearner("sarsa", p, testing::KeepawaySizedVars());
  const TileCoder& c = l->coder();
  const std::size_t nf = static_cast<std::size_t>(c.num_features()), m = static_cast<std::size_t>(c.active_per_action());
  std::vector<double> w(nf, 0.0), e(nf, 0.0);
  std::vector<int> fx(m), fa(m);
  auto q = [&](const std::vector<int>& f) {
    double s = 0;
    for (int i : f) s += w[static_cast<std::size_t>(i)];
    return s;
  };
  const double step = p.alpha / static_cast<double>(m);
  Rng lrng(21), erng(22);
  std::vector<double> s(15);
  for (int ep = 0; ep < 30; ++ep) {
    // start: e = 0, e(x) = 1
    std::fill(e.begin(), e.end(), 0.0);
    testing::RandomState(erng, s);
    int a = l->StartEpisode(s, lrng);
    c.ActiveFeatures(s, a, fx);
    for (int i : fx) e[static_cast<std::size_t>(i)] = 1.0;
    const int steps = 1 + static_cast<int>(erng.UniformInt(8));
    for (int k = 0; k <= steps; ++k) {
      const double r = erng.Uniform(0.2, 2.0);
      if (k == steps) {
        l->EndEpisode(r);
        const double delta = r - q(fx);
        for (std::size_t i = 0; i < nf; ++i) w[i] += step * delta * e[i];
        break;
      }
      testing::RandomState(erng, s);
      a = l->Step(r, s, lrng);
      c.ActiveFeatures(s, a, fa);
      const double delta = r - q(fx) + q(fa);
      for (std::size_t i = 0; i < nf; ++i) w[i] += step * delta * e[i];
      // decay, clear the other actions' features of s', replace
      for (double& v : e) v *= p.lambda;
      for (int b = 0; b < 3; ++b) {
        if (b == a) continue;
        std::vector<int> fb(m);
        c.ActiveFeatures(s, b, fb);
        for (int i : fb) e[static_cast<std::size_t>(i)] = 0.0;
      }
      for (int i : fa) e[static_cast<std::size_t>(i)] = 1.0;
      fx = fa;
    }
  }
  double max_diff = 0, max_w = 0;
  for (std::size_t i = 0; i < nf; ++i) {
    max_diff = std::max(max_diff, std::fabs(w[i] - l->weights()[i]));
    max_w = std::max(max_w, std::fabs(w[i]));
  }
  EXPECT_GT(max_w, 1e-3);
  EXPECT_LT(max_diff, 1e-12);
}

// lambda 0 takes the trace-free path, 0.8 the sparse traces
INSTANTIATE_TEST_SUITE_P(Rl, SarsaReference, ::testing::Values(0.0, 0.8));

}  // namespace
}  // namespace ka::rl
