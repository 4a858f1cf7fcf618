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

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  // A generator whose sequence is independent of this one's and of every
  // other stream number: derived from this generator's seed and `stream`
  // alone, so it does not depend on how many numbers were drawn before.
  Rng Split(std::uint64_t stream) const;

  std::uint64_t NextU64();
  // Uniform in [0, 1), 53 random bits.
  double Uniform();
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [0, n); n > 0.
  std::uint64_t UniformInt(std::uint64_t n);
  // Normal(mean, sd) by the ziggurat method (Marsaglia and Tsang 2000), no
  // cached values: the engine state alone determines the next draw.
  double Normal(double mean = 0.0, double sd = 1.0);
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
  std::uint64_t seed_;
  std::array<std::uint64_t, 4> s_;
};

// SplitMix64 finaliser, used to derive seeds.
std::uint64_t Mix64(std::uint64_t x);

}  // namespace ka
