// End-to-end keepaway throughput: 3 vs 1 episodes with perception, world
// models, trackers and agents, in simulated seconds per wall second (the
// counter `x_realtime`; the target is 20,000x on one core).
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "exp/config.h"
#include "exp/keepaway_episode.h"
#include "keepaway/policy.h"

namespace ka::exp {
namespace {

// Plays episode after episode of `behavior` with the keepers on `tracker`.
void RunEpisodes(benchmark::State& state, const char* behavior, const char* tracker) {
  Config c;
  double sim_s = 0;
  int episode = 0;
  for (auto _ : state) {
    std::vector<std::unique_ptr<keepaway::KeeperPolicy>> owned;
    std::vector<keepaway::KeeperPolicy*> policies;
    for (int k = 0; k < c.keepaway.keepers; ++k) {
      owned.push_back(std::move(keepaway::MakeBaselinePolicy(behavior, c.keepaway.keepers, c.keepaway.takers)).value());
      policies.push_back(owned.back().get());
    }
    auto r = RunKeepawayEpisode(c, {episode++ % 64, 1, tracker, "ekf"}, policies);
    benchmark::DoNotOptimize(r);
    sim_s += r->duration_s;
  }
  state.counters["sim_s"] = benchmark::Counter(sim_s);
  state.counters["x_realtime"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}

void BM_Keepaway3v1AlwaysHoldEkf(benchmark::State& s) { RunEpisodes(s, "always-hold", "ekf"); }
void BM_Keepaway3v1RandomNaive(benchmark::State& s) { RunEpisodes(s, "random", "naive"); }
void BM_Keepaway3v1HandCodedEkf(benchmark::State& s) { RunEpisodes(s, "hand-coded", "ekf"); }
BENCHMARK(BM_Keepaway3v1AlwaysHoldEkf)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Keepaway3v1RandomNaive)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Keepaway3v1HandCodedEkf)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace ka::exp
