// The plane and space helpers' elementary functions against the standard
// library's, on angles and directions typical of the simulation.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "geometry/geometry.h"

namespace ka {
namespace {

std::vector<double> Angles() {
  std::vector<double> a(1024);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = -3.5 + 7.0 * static_cast<double>((i * 389) % 1024) / 1024.0;
  return a;
}

void BM_StdSinCos(benchmark::State& state) {
  const auto a = Angles();
  std::size_t i = 0;
  for (auto _ : state) {
    const double x = a[i++ & 1023];
    benchmark::DoNotOptimize(std::sin(x) + std::cos(x));
  }
}
void BM_SinCos(benchmark::State& state) {
  const auto a = Angles();
  std::size_t i = 0;
  for (auto _ : state) {
    double s, c;
    SinCos(a[i++ & 1023], &s, &c);
    benchmark::DoNotOptimize(s + c);
  }
}
void BM_StdAtan2(benchmark::State& state) {
  const auto a = Angles();
  std::size_t i = 0;
  for (auto _ : state) {
    const double x = a[i & 1023], y = a[(i + 517) & 1023];
    ++i;
    benchmark::DoNotOptimize(std::atan2(y, x));
  }
}
void BM_Atan2(benchmark::State& state) {
  const auto a = Angles();
  std::size_t i = 0;
  for (auto _ : state) {
    const double x = a[i & 1023], y = a[(i + 517) & 1023];
    ++i;
    benchmark::DoNotOptimize(Atan2(y, x));
  }
}
BENCHMARK(BM_StdSinCos);
BENCHMARK(BM_SinCos);
BENCHMARK(BM_StdAtan2);
BENCHMARK(BM_Atan2);

}  // namespace
}  // namespace ka
