// Predict + Update per tracker on a shared synthetic sequence (a walking,
// turning robot, a rolled and re-kicked ball, SimSpark-shaped noise).
#include <benchmark/benchmark.h>

#include "core/rng.h"
#include "track/factory.h"
#include "track/synthetic.h"

namespace ka::track {
namespace {

const std::vector<SyntheticStep>& Steps() {
  static const std::vector<SyntheticStep> steps = [] {
    SyntheticParams p;
    p.cycles = 3000;
    p.vision_interval = 1;  // a measurement every cycle: each iteration is Predict + Update
    p.kick_interval_s = 3.0;
    p.extra_sigma_m = 0.005;
    Rng rng(2024);
    return MakeSynthetic(p, rng);
  }();
  return steps;
}

void BM_PredictUpdate(benchmark::State& state, const std::string& name) {
  auto t = std::move(MakeTracker(name, TrackParams{})).value();
  const auto& steps = Steps();
  std::size_t i = 0;
  for (auto _ : state) {
    const SyntheticStep& s = steps[i];
    t->Predict(s.motion, 0.02);
    t->Update(s.z);
    benchmark::DoNotOptimize(t->Estimate());
    if (++i == steps.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PredictOnly(benchmark::State& state, const std::string& name) {
  auto t = std::move(MakeTracker(name, TrackParams{})).value();
  const auto& steps = Steps();
  std::size_t i = 0;
  for (auto _ : state) {
    // re-seed now and then so an unseen tracker stays valid
    if (i % 100 == 0) t->Update(steps[i].z);
    t->Predict(steps[i].motion, 0.02);
    benchmark::DoNotOptimize(t->Estimate());
    if (++i == steps.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

const int kRegistered = [] {
  for (const std::string& n : TrackerNames()) {
    benchmark::RegisterBenchmark(("PredictUpdate/" + n).c_str(), BM_PredictUpdate, n);
    benchmark::RegisterBenchmark(("PredictOnly/" + n).c_str(), BM_PredictOnly, n);
  }
  return 0;
}();

}  // namespace
}  // namespace ka::track
