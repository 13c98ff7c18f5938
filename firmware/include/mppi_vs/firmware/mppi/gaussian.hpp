// Standard-normal noise for the MPPI rollouts: one xorshift128+ stream per
// (control step, sample), derived from one seed through splitmix64, and a
// Box-Muller transform built from + - * / sqrt and integer bit operations
// only, written branch-free over a block of lanes (one lane per sample) so
// that the compiler can run the lanes side by side in SIMD registers with the
// same IEEE operations in every lane: the same bits on every target.
#pragma once

#include <cstdint>
#include <cstring>

#include "mppi_vs/firmware/rng.hpp"
#include "mppi_vs/model/math.hpp"

namespace mppi_vs::mppi {

/// The seed of the stream of sample k at control step n.
inline std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t step, std::uint64_t sample) {
  std::uint64_t s = seed ^ (step * 0xD1B54A32D192ED03ull);
  s = splitmix64(s) ^ (sample * 0xABC98388FB8FAC03ull);
  return splitmix64(s);
}

namespace detail {

inline float bits_to_float(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}
inline std::uint32_t float_to_bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

// log(u) for u in [2^-24, 1] (normal floats): u = m 2^e, m in [sqrt(1/2), sqrt(2)).
inline float log_unit(float u) {
  const std::uint32_t bits = float_to_bits(u);
  // Add (1 - sqrt(1/2)) worth of mantissa so the exponent rounds at sqrt(2).
  const std::uint32_t shifted = bits + (0x3F800000u - 0x3F3504F3u);
  const std::int32_t e = static_cast<std::int32_t>(shifted >> 23) - 127;
  const float m = bits_to_float((shifted & 0x007FFFFFu) + 0x3F3504F3u);
  const float s = (m - 1.0f) / (m + 1.0f);  // |s| <= 0.1716
  const float z = s * s;
  const float series = z * (1.0f / 3 + z * (1.0f / 5 + z * (1.0f / 7 + z * (1.0f / 9 + z * (1.0f / 11)))));
  const float ef = static_cast<float>(e);
  return ef * 0.693145751953125f + ((2.0f * s + 2.0f * s * series) + ef * 1.428606765330187045e-06f);
}

// sin and cos of 2 pi m / 2^24 for a 24-bit integer m, without a branch.
inline void sincos_turns24(std::uint32_t m, float& s, float& c) {
  const std::uint32_t quadrant = m >> 22;
  // Angle inside the quadrant, shifted to [-pi/4, pi/4).
  const float a =
      static_cast<float>(static_cast<std::int32_t>(m & 0x3FFFFFu) - 0x200000) * (6.28318530717958647692f / 16777216.0f);
  const float z = a * a;
  // Taylor series to a^9 / a^10: error < 2e-9 on |a| <= pi/4.
  const float sa =
      a * (1.0f - z * (1.0f / 6) * (1.0f - z * (1.0f / 20) * (1.0f - z * (1.0f / 42) * (1.0f - z * (1.0f / 72)))));
  const float ca =
      1.0f -
      z * 0.5f *
          (1.0f - z * (1.0f / 12) * (1.0f - z * (1.0f / 30) * (1.0f - z * (1.0f / 56) * (1.0f - z * (1.0f / 90)))));
  // Inside the quadrant the angle is a + pi/4: sin = (sa + ca) / sqrt2, cos = (ca - sa) / sqrt2.
  const float kInvSqrt2 = 0.70710678118654752440f;
  const float s0 = (sa + ca) * kInvSqrt2, c0 = (ca - sa) * kInvSqrt2;
  // Quadrant q rotates by q pi/2: (s, c) -> (c, -s) -> (-s, -c) -> (-c, s).
  const bool odd = (quadrant & 1u) != 0;
  const float s1 = odd ? c0 : s0, c1 = odd ? s0 : c0;
  const std::uint32_t sign_s = (quadrant >> 1) << 31;                      // q = 2, 3: -sin
  const std::uint32_t sign_c = ((quadrant ^ (quadrant >> 1)) & 1u) << 31;  // q = 1, 2: -cos
  s = bits_to_float(float_to_bits(s1) ^ sign_s);
  c = bits_to_float(float_to_bits(c1) ^ sign_c);
}

}  // namespace detail

/// L independent xorshift128+ streams side by side, producing standard
/// normal pairs by Box-Muller. Lane l of a block is one sample.
template <int L>
struct GaussianLanes {
  alignas(64) std::uint64_t s0[L];
  alignas(64) std::uint64_t s1[L];

  /// Seeds lane l with the stream of sample first_sample + stride l at the
  /// control step (stride 2: the first samples of antithetic pairs, whose
  /// second samples need no stream of their own).
  void seed(std::uint64_t seed, std::uint64_t step, std::uint64_t first_sample, std::uint64_t stride = 1) {
    for (int l = 0; l < L; ++l) {
      std::uint64_t st = stream_seed(seed, step, first_sample + stride * static_cast<std::uint64_t>(l));
      s0[l] = splitmix64(st);
      s1[l] = splitmix64(st) | 1u;  // never all zero
    }
  }

  /// Two standard normal numbers per lane from one 64-bit draw.
  void next_pair(float (&z0)[L], float (&z1)[L]) {
    float z[2][L];
    next_pairs_first<L, 1>(z);
    for (int l = 0; l < L; ++l) {
      z0[l] = z[0][l];
      z1[l] = z[1][l];
    }
  }

  /// P successive next_pair draws on lanes 0 .. N - 1 only, pair p into
  /// z[2 p] and z[2 p + 1]; the other lanes' streams stay where they are.
  /// One call for the P draws lets the lanes' P Box-Muller chains (a divide,
  /// a polynomial, a square root) overlap.
  template <int N, int P>
  void next_pairs_first(float (&z)[2 * P][N]) {
    static_assert(N >= 1 && N <= L && P >= 1, "GaussianLanes: N lanes out of range");
    for (int l = 0; l < N; ++l)
      for (int p = 0; p < P; ++p) {
        const std::uint64_t r = xorshift128plus_next(s0[l], s1[l]);
        // u1 in (0, 1] from the top 24 bits, the angle from the next 24.
        const float u1 = static_cast<float>(static_cast<std::uint32_t>(r >> 40) + 1u) * 0x1.0p-24f;
        const float radius = dmath::sqrt(-2.0f * detail::log_unit(u1));
        float s, c;
        detail::sincos_turns24(static_cast<std::uint32_t>(r >> 16) & 0xFFFFFFu, s, c);
        z[2 * p][l] = radius * c;
        z[2 * p + 1][l] = radius * s;
      }
  }
};

}  // namespace mppi_vs::mppi
