// Learning throughput: one learning run (3 keepers, SMDP Sarsa(lambda),
// EKF ball localization) playing episodes with learning on, in simulated
// seconds per wall second (`x_realtime`). The target, 25 simulated hours in
// under ten seconds on one core, is x_realtime >= 9000.
#include <benchmark/benchmark.h>

#include "exp/config.h"
#include "exp/learn.h"

namespace ka::exp {
namespace {

void BM_LearnEpisodes(benchmark::State& state, const char* learner) {
  Config c;
  LearnOptions o;
  o.hours = 1e6;  // never done: the benchmark decides how many episodes
  o.learner = learner;
  auto run = LearnRun::Create(c, o, "ekf", 0);
  for (auto _ : state) {
    Status s = (*run)->PlayEpisode();
    benchmark::DoNotOptimize(s);
  }
  state.counters["sim_s"] = benchmark::Counter((*run)->sim_seconds());
  state.counters["x_realtime"] = benchmark::Counter((*run)->sim_seconds(), benchmark::Counter::kIsRate);
}
void BM_LearnSarsaEkf(benchmark::State& s) { BM_LearnEpisodes(s, "sarsa"); }
void BM_LearnTrueOnlineSarsaEkf(benchmark::State& s) { BM_LearnEpisodes(s, "true-online-sarsa"); }
BENCHMARK(BM_LearnSarsaEkf)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_LearnTrueOnlineSarsaEkf)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace ka::exp
