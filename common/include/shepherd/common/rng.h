// Deterministic pseudo-random numbers, identical on every machine and compiler.
//
// Contract: the sequence of values depends only on the seed (and the calls made), never on
// the platform or the standard library: the distributions are implemented here, not taken
// from <random>, whose distributions differ between library implementations.
// Not thread-safe: give each thread (each robot, each engine) its own Rng.
#pragma once

#include <array>
#include <bit>
#include <cstdint>

namespace shepherd {

class Rng {
 public:
  // The four words of the generator's state (xoshiro256**), for checkpoints.
  using State = std::array<std::uint64_t, 4>;

  explicit Rng(std::uint64_t seed = 0);

  static Rng FromState(const State& state);
  const State& state() const { return state_; }

  // 64 uniformly random bits. Inline (with Uniform): the simulator draws 11 a robot a step,
  // and the call cost 7% of an episode (docs/performance.md).
  std::uint64_t NextU64() {
    const std::uint64_t result = std::rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = std::rotl(state_[3], 45);
    return result;
  }
  // Uniform in [0, 1), 53 bits of precision.
  double Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [lo, hi] (both inclusive), without modulo bias. Requires lo <= hi.
  std::int64_t UniformInt(std::int64_t lo, std::int64_t hi);
  // Standard normal N(0, 1) (Box-Muller; one value per call, no cached spare so that the
  // state alone describes the generator).
  double Normal();
  double Normal(double mean, double sd) { return mean + sd * Normal(); }
  // True with probability p (p <= 0: never, p >= 1: always).
  bool Bernoulli(double p);

 private:
  State state_;
};

// SplitMix64 finaliser: a bijective mix of 64 bits, used to expand and derive seeds.
std::uint64_t MixBits(std::uint64_t x);

}  // namespace shepherd
