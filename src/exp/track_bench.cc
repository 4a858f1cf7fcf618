// End-to-end speed of `track`: the simulator, the agent's perception and
// every tracker, for one soccer run until the goal. The counter
// x_realtime is simulated seconds per wall-clock second.
#include <benchmark/benchmark.h>

#include "exp/track_experiment.h"

namespace ka::exp {
namespace {

void BM_TrackSoccerRun(benchmark::State& state) {
  Config c;
  TrackOptions o;
  o.runs = 1;
  o.threads = 1;
  double sim_s = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    o.seed = seed++;
    auto r = RunTrackExperiment(c, o);
    if (!r.ok()) state.SkipWithError(r.status().message().c_str());
    sim_s += r->sim_seconds;
  }
  state.counters["x_realtime"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrackSoccerRun)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_TrackStandingRun(benchmark::State& state) {
  Config c;
  c.standing.duration_s = 30;
  TrackOptions o;
  o.runs = 1;
  o.scenario = "standing";
  double sim_s = 0;
  for (auto _ : state) {
    auto r = RunTrackExperiment(c, o);
    if (!r.ok()) state.SkipWithError(r.status().message().c_str());
    sim_s += r->sim_seconds;
  }
  state.counters["x_realtime"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrackStandingRun)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace ka::exp
