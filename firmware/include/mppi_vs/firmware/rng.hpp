// Random numbers with the same bits on every target: splitmix64 for seeding
// and stream derivation, xorshift128+ (Vigna 2014) for the streams.
#pragma once

#include <cstdint>

namespace mppi_vs {

/// splitmix64 step: advances state and returns a well-mixed 64-bit value.
inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// One xorshift128+ step of the state (s0, s1): the next 64-bit output.
/// GaussianLanes runs one per lane; Xorshift128Plus wraps one.
inline std::uint64_t xorshift128plus_next(std::uint64_t& s0, std::uint64_t& s1) {
  std::uint64_t x = s0;
  const std::uint64_t y = s1;
  s0 = y;
  x ^= x << 23;
  s1 = x ^ y ^ (x >> 17) ^ (y >> 26);
  return s1 + y;
}

/// xorshift128+; never all-zero state when seeded through splitmix64.
class Xorshift128Plus {
 public:
  explicit Xorshift128Plus(std::uint64_t seed = 1) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    s0_ = splitmix64(seed);
    s1_ = splitmix64(seed);
    if ((s0_ | s1_) == 0) s1_ = 1;
  }

  std::uint64_t next() { return xorshift128plus_next(s0_, s1_); }

  /// Uniform in [0, 1) with 53 random bits.
  double uniform_double() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [0, 1) with 24 random bits.
  float uniform_float() { return static_cast<float>(next() >> 40) * 0x1.0p-24f; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform_double(); }

 private:
  std::uint64_t s0_ = 0;
  std::uint64_t s1_ = 0;
};

}  // namespace mppi_vs
