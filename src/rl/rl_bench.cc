// One SMDP decision at the paper's size: 15 state variables x 32 tilings x
// 3 actions (features of all three actions, three action values, the update).
// docs/learning.md records the figures.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "rl/sarsa.h"
#include "rl/test_smdps.h"
#include "rl/true_online_sarsa.h"

namespace ka::rl {
namespace {

// A fixed cycle of random states, so the state draw is not measured.
std::vector<std::vector<double>> States() {
  Rng rng(1);
  std::vector<std::vector<double>> s(1024, std::vector<double>(15));
  for (auto& x : s) testing::RandomState(rng, x);
  return s;
}

void DecisionStep(benchmark::State& bm, std::string_view kind, double lambda, int table_size) {
  const SarsaParams p{.lambda = lambda, .table_size = table_size};
  auto made = MakeLearner(kind, p, testing::KeepawaySizedVars(), 3);
  KA_CHECK(made.ok());
  std::unique_ptr<TileCodedLearner> l = std::move(*made);
  const auto states = States();
  Rng rng(2);
  l->StartEpisode(states[0], rng);
  std::size_t i = 1;
  // warm up so the traces reach their steady size
  for (int k = 0; k < 2000; ++k) l->Step(0.2, states[k % states.size()], rng);
  for (auto _ : bm) {
    benchmark::DoNotOptimize(l->Step(0.2, states[i], rng));
    i = (i + 1) % states.size();
  }
  bm.counters["traces"] = l->traces().size();
}

void BM_SarsaStep_Dense_Lambda0(benchmark::State& bm) { DecisionStep(bm, "sarsa", 0.0, 0); }
void BM_SarsaStep_Dense_Lambda09(benchmark::State& bm) { DecisionStep(bm, "sarsa", 0.9, 0); }
void BM_SarsaStep_Hashed2e20_Lambda0(benchmark::State& bm) { DecisionStep(bm, "sarsa", 0.0, 1 << 20); }
void BM_TrueOnlineStep_Dense_Lambda0(benchmark::State& bm) { DecisionStep(bm, "true-online-sarsa", 0.0, 0); }
void BM_TrueOnlineStep_Dense_Lambda09(benchmark::State& bm) { DecisionStep(bm, "true-online-sarsa", 0.9, 0); }
BENCHMARK(BM_SarsaStep_Dense_Lambda0);
BENCHMARK(BM_SarsaStep_Dense_Lambda09);
BENCHMARK(BM_SarsaStep_Hashed2e20_Lambda0);
BENCHMARK(BM_TrueOnlineStep_Dense_Lambda0);
BENCHMARK(BM_TrueOnlineStep_Dense_Lambda09);

void TileCoding(benchmark::State& bm, int table_size) {
  const TileCoder c({.vars = testing::KeepawaySizedVars(), .num_actions = 3, .table_size = table_size});
  const auto states = States();
  std::vector<int> out(static_cast<std::size_t>(3 * c.active_per_action()));
  std::size_t i = 0;
  for (auto _ : bm) {
    c.AllActionFeatures(states[i], out);
    benchmark::DoNotOptimize(out.data());
    i = (i + 1) % states.size();
  }
}
void BM_TileCoding_Dense(benchmark::State& bm) { TileCoding(bm, 0); }
void BM_TileCoding_Hashed(benchmark::State& bm) { TileCoding(bm, 1 << 20); }
BENCHMARK(BM_TileCoding_Dense);
BENCHMARK(BM_TileCoding_Hashed);

}  // namespace
}  // namespace ka::rl
