// The environment's costs: one decision (always hold: the simulation from
// one decision to the next, the counter `decisions_per_s`) and one copy of
// an episode mid-way (a snapshot for search).
#include <benchmark/benchmark.h>

#include "env/keepaway_env.h"
#include "env/test_setup_for_test.h"

namespace ka::env {
namespace {

KeepawayGame BenchGame() { return KeepawayGame::Create(testing::DefaultTestSetup(), 1).value(); }

void BM_EnvHoldDecision(benchmark::State& state) {
  const KeepawayGame g = BenchGame();
  int episode = 0;
  KeepawayEpisode e = KeepawayEpisode::Create(g, episode).value();
  long long decisions = 0;
  for (auto _ : state) {
    while (e.done()) e = KeepawayEpisode::Create(g, ++episode % 64).value();
    benchmark::DoNotOptimize(e.Act(0));
    ++decisions;
  }
  state.counters["decisions_per_s"] = benchmark::Counter(static_cast<double>(decisions), benchmark::Counter::kIsRate);
}

void BM_EnvCopy(benchmark::State& state) {
  const KeepawayGame g = BenchGame();
  KeepawayEpisode e = KeepawayEpisode::Create(g, 0).value();
  for (int i = 0; i < 20 && !e.done(); ++i) (void)e.Act(0);
  for (auto _ : state) {
    KeepawayEpisode copy = e;
    benchmark::DoNotOptimize(copy);
  }
}

BENCHMARK(BM_EnvHoldDecision)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_EnvCopy)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ka::env
