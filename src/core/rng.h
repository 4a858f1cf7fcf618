// Deterministic random numbers: one engine (xoshiro256**), our own
// distributions, and Split(stream) for independent, named streams.
//
// The standard library's distributions are implementation-defined, so the
// same seed would give different numbers with another library; everything
// here is specified bit for bit.
#pragma once

#include <array>
#include <cstdint>

namespace ka {

namespace detail {
// The ziggurat's layer tables (rng.cc), built before any static object
// defined after this header in any file.
struct Ziggurat {
  std::uint32_t k[128];
  double w[128];
  double f[128];
  Ziggurat();
};
inline const Ziggurat kZiggurat;
}  // namespace detail

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  // A generator whose sequence is independent of this one's and of every
  // other stream number: derived from this generator's seed and `stream`
  // alone, so it does not depend on how many numbers were drawn before.
  Rng Split(std::uint64_t stream) const;

  // xoshiro256** (Blackman and Vigna), inline: the simulator draws over a
  // hundred numbers per cycle.
  std::uint64_t NextU64() {
    const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1), 53 random bits.
  double Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [0, n); n > 0.
  std::uint64_t UniformInt(std::uint64_t n);
  // Normal(mean, sd) by the ziggurat method (Marsaglia and Tsang 2000), no
  // cached values: the engine state alone determines the next draw.
  // The layer's rectangle (about 99 % of draws) inline, the rest in NormalSlow.
  double Normal(double mean = 0.0, double sd = 1.0) {
    const std::uint64_t u = NextU64();
    const auto hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(u >> 32));
    const int iz = static_cast<int>(u & 127);
    const std::uint32_t abs_hz = hz < 0 ? static_cast<std::uint32_t>(-static_cast<std::int64_t>(hz)) : static_cast<std::uint32_t>(hz);
    if (abs_hz < detail::kZiggurat.k[iz]) return mean + sd * (static_cast<double>(hz) * detail::kZiggurat.w[iz]);
    return NormalSlow(mean, sd, u);
  }
  bool Bernoulli(double p) { return Uniform() < p; }

  std::uint64_t seed() const { return seed_; }

  // The full engine state, for checkpoints: restoring it continues the
  // sequence exactly.
  struct State {
    std::uint64_t seed = 0;
    std::array<std::uint64_t, 4> s{};
  };
  State state() const { return {seed_, s_}; }
  void set_state(const State& st) {
    seed_ = st.seed;
    s_ = st.s;
  }

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  double NormalSlow(double mean, double sd, std::uint64_t u);

  std::uint64_t seed_;
  std::array<std::uint64_t, 4> s_;
};

// SplitMix64 finaliser, used to derive seeds.
std::uint64_t Mix64(std::uint64_t x);

}  // namespace ka
