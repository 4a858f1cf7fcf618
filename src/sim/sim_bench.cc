// Benchmarks of the embedded simulator's hot paths: the free ball step and
// the camera's Observe (about ten objects per agent every third cycle).
#include <benchmark/benchmark.h>

#include "core/rng.h"
#include "sim/ball.h"
#include "sim/io/camera.h"
#include "sim/vision.h"

namespace ka::sim {
namespace {

constexpr double kDt = 0.02;  // s, one server cycle

// a ball rolling on the ground, restarted when it stops
void BM_StepBallRolling(benchmark::State& state) {
  const BallParams p;
  BallState b;
  SetBallVelocity(b, {3, 1, 0});
  for (auto _ : state) {
    StepBall(b, p, kDt);
    if (b.vel.x == 0) SetBallVelocity(b, {3, 1, 0});
    benchmark::DoNotOptimize(b);
  }
}
BENCHMARK(BM_StepBallRolling);

// a lobbed ball: flight, bounces with impact search, then rolling
void BM_StepBallLob(benchmark::State& state) {
  const BallParams p;
  BallState b;
  int steps = 0;
  for (auto _ : state) {
    if (steps++ % 150 == 0) {
      b = BallState{};
      SetBallVelocity(b, {4, 0.5, 3});
    }
    StepBall(b, p, kDt);
    benchmark::DoNotOptimize(b);
  }
}
BENCHMARK(BM_StepBallLob);

CameraPose BenchCamera() {
  return ToField(ComputeCameraPose({}, {0.02, -0.03, 0.01}, 0.4, -0.3), {{-1, 0.5}, 0.3});
}

// one visible point: cone test, three normals, rounding
void BM_ObserveVisible(benchmark::State& state) {
  const VisionParams p;
  const CameraPose cam = BenchCamera();
  Rng rng(1);
  const Vec3 cal = DrawCalibrationOffset(p, rng);
  Vec3 ball{2.5, 1.8, 0.04};
  for (auto _ : state) {
    ball.x += 1e-6;  // a new point each time
    benchmark::DoNotOptimize(Observe(p, cam, ball, cal, rng));
  }
}
BENCHMARK(BM_ObserveVisible);

// the same without noise: geometry, cone and rounding only
void BM_ObserveVisibleNoiseOff(benchmark::State& state) {
  VisionParams p;
  p.noise = false;
  const CameraPose cam = BenchCamera();
  Rng rng(1);
  Vec3 ball{2.5, 1.8, 0.04};
  for (auto _ : state) {
    ball.x += 1e-6;
    benchmark::DoNotOptimize(Observe(p, cam, ball, {}, rng));
  }
}
BENCHMARK(BM_ObserveVisibleNoiseOff);

// a point behind the camera: rejected by the cone test, no draws
void BM_ObserveOutOfCone(benchmark::State& state) {
  const VisionParams p;
  const CameraPose cam = BenchCamera();
  Rng rng(1);
  Vec3 pt{-6, -3, 0.04};
  for (auto _ : state) {
    pt.x -= 1e-6;
    benchmark::DoNotOptimize(Observe(p, cam, pt, {}, rng));
  }
}
BENCHMARK(BM_ObserveOutOfCone);

// a camera frame of a keepaway agent: ball, 8 landmarks, 3 robots x 3 parts
void BM_ObserveFrame(benchmark::State& state) {
  const VisionParams p;
  const CameraPose cam = BenchCamera();
  Rng rng(2);
  const Vec3 cal = DrawCalibrationOffset(p, rng);
  const Vec3 pts[] = {{2.5, 1.8, 0.04},  {15, 10, 0},      {15, -10, 0},     {-15, 10, 0},    {-15, -10, 0},
                      {15, 1.05, 0.8},   {15, -1.05, 0.8}, {-15, 1.05, 0.8}, {-15, -1.05, 0.8}, {1, 2, 0.54},
                      {1, 2.05, 0.02},   {1, 1.95, 0.02},  {3, -1, 0.54},    {3, -0.95, 0.02}, {3, -1.05, 0.02},
                      {0.5, -2, 0.54},   {0.5, -1.95, 0.02}, {0.5, -2.05, 0.02}};
  for (auto _ : state) {
    int seen = 0;
    for (const Vec3& q : pts) seen += Observe(p, cam, q, cal, rng).has_value();
    benchmark::DoNotOptimize(seen);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(sizeof pts / sizeof pts[0]));
}
BENCHMARK(BM_ObserveFrame);

}  // namespace
}  // namespace ka::sim
