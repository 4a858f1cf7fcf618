#include "core/rng.h"

#include <cmath>
#include <numbers>

namespace ka {

std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Rng::Rng(std::uint64_t seed) : seed_(seed) {
  // fill the state with SplitMix64 outputs, as the xoshiro authors advise
  std::uint64_t x = seed;
  for (auto& w : s_) {
    x += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    w = z ^ (z >> 31);
  }
}

Rng Rng::Split(std::uint64_t stream) const {
  return Rng(Mix64(seed_ ^ Mix64(stream + 0x632be59bd9b4e019ULL)));
}

std::uint64_t Rng::UniformInt(std::uint64_t n) {
  // rejection sampling removes the modulo bias
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x;
  do {
    x = NextU64();
  } while (x >= limit);
  return x % n;
}

namespace detail {

// The tables of the ziggurat method (Marsaglia and Tsang, "The Ziggurat
// Method for Generating Random Variables", J. Stat. Software 5(8), 2000),
// with 128 layers, computed once from the method's two constants.
Ziggurat::Ziggurat() {
  const double m1 = 2147483648.0;  // 2^31
  const double vn = 9.91256303526217e-3;
  double dn = 3.442619855899, tn = dn;
  const double q = vn / std::exp(-0.5 * dn * dn);
  k[0] = static_cast<std::uint32_t>((dn / q) * m1);
  k[1] = 0;
  w[0] = q / m1;
  w[127] = dn / m1;
  f[0] = 1.0;
  f[127] = std::exp(-0.5 * dn * dn);
  for (int i = 126; i >= 1; --i) {
    dn = std::sqrt(-2.0 * std::log(vn / dn + std::exp(-0.5 * dn * dn)));
    k[i + 1] = static_cast<std::uint32_t>((dn / tn) * m1);
    tn = dn;
    f[i] = std::exp(-0.5 * dn * dn);
    w[i] = dn / m1;
  }
}

}  // namespace detail

double Rng::NormalSlow(double mean, double sd, std::uint64_t u) {
  // the draw u missed its layer's rectangle: the tail (layer 0) or the wedge
  // between layers decides; failing both, a fresh draw as Normal makes it
  const detail::Ziggurat& z = detail::kZiggurat;
  constexpr double kR = 3.442619855899;
  const auto hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(u >> 32));
  const int iz = static_cast<int>(u & 127);
  if (iz == 0) {
    double tx, ty;
    do {
      tx = -std::log(1.0 - Uniform()) / kR;
      ty = -std::log(1.0 - Uniform());
    } while (ty + ty < tx * tx);
    return mean + sd * (hz > 0 ? kR + tx : -kR - tx);
  }
  const double x = static_cast<double>(hz) * z.w[iz];
  if (z.f[iz] + Uniform() * (z.f[iz - 1] - z.f[iz]) < std::exp(-0.5 * x * x)) return mean + sd * x;
  return Normal(mean, sd);
}

}  // namespace ka
