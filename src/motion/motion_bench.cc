// The motion layer's cost per cycle: leg IK seeded with the last cycle's
// solution, as a walk calls it (two legs per robot per cycle), and the
// whole walk's cycle.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/rng.h"
#include "motion/engine.h"
#include "motion/leg_kinematics.h"
#include "motion/walk.h"

namespace ka::motion {
namespace {

void BM_LegInverseSeeded(benchmark::State& state) {
  const NaoModel model = *NaoModel::ForType(0);
  const LegGeometry& g = model.leg(Side::kLeft);
  const FootPose n = NeutralFoot(g);
  LegAngles q{};
  int k = 0;
  for (auto _ : state) {
    // a foot moving along a step: 2 cm up and 8 cm forward over 25 cycles
    const double ph = (k++ % 25) / 25.0;
    FootPose t = n;
    t.ankle += Eigen::Vector3d(-0.04 + 0.08 * ph, 0, 0.03 + 0.02 * std::sin(3.14159265 * ph));
    const IkResult r = LegInverse(g, t, q);
    q = r.q;
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_LegInverseSeeded);

void BM_LegForward(benchmark::State& state) {
  const NaoModel model = *NaoModel::ForType(0);
  const LegGeometry& g = model.leg(Side::kLeft);
  LegAngles q{0.1, 0.05, 0.4, -0.8, 0.4, -0.05};
  for (auto _ : state) {
    q[kKnee] += 1e-9;
    benchmark::DoNotOptimize(LegForward(g, q));
  }
}
BENCHMARK(BM_LegForward);

// One robot's walk per cycle: the gait plan and both legs' IK, under
// commands that change every second (omnidirectional, with the gyro fed back).
void BM_WalkStep(benchmark::State& state) {
  const NaoModel model = *NaoModel::ForType(0);
  Walk w(model, WalkParams{});
  Rng rng(1);
  BodySensors b;
  WalkRequest r;
  int k = 0;
  for (auto _ : state) {
    if (k++ % 50 == 0) r = {rng.Uniform(-0.25, 0.5), rng.Uniform(-0.2, 0.2), rng.Uniform(-1.5, 1.5)};
    b.gyro_rps.z() = 0.8 * r.omega_rps;
    w.Step(r, &b);
    benchmark::DoNotOptimize(w.legs());
  }
}
BENCHMARK(BM_WalkStep);

// The whole motion layer per robot per cycle, as the live agent runs it:
// the torso estimate, fall detection, the walk under changing commands and
// every hinge's speed from the joint controllers.
void BM_MotionCycle(benchmark::State& state) {
  const NaoModel model = *NaoModel::ForType(0);
  EngineParams ep;
  ep.settle_s = 0;
  MotionEngine e(model, WalkParams{}, ImuParams{}, FallParams{}, ep);
  BodyController body(model);
  Rng rng(1);
  BodySensors b;
  b.acc_mps2 = {0, 0, 9.81};
  MotionRequest r;
  int k = 0;
  for (auto _ : state) {
    if (k++ % 50 == 0) r.walk = {rng.Uniform(-0.25, 0.5), rng.Uniform(-0.2, 0.2), rng.Uniform(-1.5, 1.5)};
    b.gyro_rps.z() = 0.8 * r.walk.omega_rps;
    e.Step(b, r, 0.02);
    benchmark::DoNotOptimize(body.Command(e.targets(), b.joints));
  }
}
BENCHMARK(BM_MotionCycle);

}  // namespace
}  // namespace ka::motion
