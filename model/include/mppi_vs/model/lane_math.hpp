// Float forms of the functions that the MPPI lane loops call per sample and
// step (dmath::sin, cos and exp, the theta-u rotation and interaction matrix
// of pose.hpp). On SIMD targets every branch is computed and the result
// selected, so that GCC and Clang can run a loop over lanes in SIMD
// registers (a branchy call per lane keeps the loop scalar); on Cortex-M only
// the branch that applies (Form, below). Each function performs the IEEE
// operations of its scalar counterpart in the same order (it calls the same
// kernels and series), so it returns the same bits wherever that one is
// defined (NaN for NaN, not necessarily the same NaN payload);
// tests/model/test_lane_math.cpp checks it against the scalar code.
#pragma once

#include <cstdint>
#include <limits>

#include "mppi_vs/model/pose.hpp"

namespace mppi_vs::lanes {

/// How a lane function evaluates its branches. kBranchFree computes every
/// branch and selects the result, so that a loop over lanes runs in SIMD
/// registers. kBranchy takes only the branch that applies; it is for targets
/// with no float SIMD (Cortex-M: the FPv5 FPU is scalar), where computing the
/// other branch is pure cost: the exponential of a deeply negative argument,
/// the small-angle series, and their non-pipelined divisions (VDIV.F32, 16
/// cycles of latency on a Cortex-M7). Both forms return the same bits.
enum class Form : std::uint8_t { kBranchFree, kBranchy };
// MPPI_VS_LANE_INLINE: a lane function left as a call inside a lane loop
// keeps that loop scalar (the call may clobber memory), and GCC stops
// inlining the theta-u kernels once a translation unit calls them from a few
// places, so SIMD targets force it. Cortex-M has no SIMD loop to keep, and
// forcing would cost flash (9 KB on the embedded image).
#if defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M'
inline constexpr Form kTargetForm = Form::kBranchy;
#define MPPI_VS_LANE_INLINE inline
#else
inline constexpr Form kTargetForm = Form::kBranchFree;
#define MPPI_VS_LANE_INLINE [[gnu::always_inline]] inline
#endif

// Selections and signs as bit operations on the float's representation: a
// ternary or a branch here is what compilers turn back into control flow
// (jump threading), and a loop with control flow is not vectorized.
inline std::uint32_t mask(bool c) { return 0u - static_cast<std::uint32_t>(c); }
inline float select(std::uint32_t m, float a, float b) {
  using dmath::detail::from_bits;
  using dmath::detail::to_bits;
  return from_bits<float>((to_bits(a) & m) | (to_bits(b) & ~m));
}
inline float flip_sign(float a, std::uint32_t sign_bit) {
  return dmath::detail::from_bits<float>(dmath::detail::to_bits(a) ^ sign_bit);
}
/// |a| with the sign bit cleared: unlike dmath::abs, abs(-0) = +0; only used
/// where that makes no difference (comparisons, or a - b with b != 0).
inline float abs(float a) { return dmath::detail::from_bits<float>(dmath::detail::to_bits(a) & 0x7FFFFFFFu); }

/// s = dmath::sin(x), c = dmath::cos(x) [x in rad], bit for bit for every x:
/// NaN, as there, from |x| = 3.3e9 on and for a non-finite x, where the
/// reduction's x 2/pi would overflow an int (UB); dmath's accurate range is
/// |x| < 6000.
MPPI_VS_LANE_INLINE void sincos(float x, float& s, float& c) {
  const std::uint32_t in_range = mask(abs(x) < dmath::detail::kMaxTrigArg<float>);  // false for NaN
  float r = 0.0f;
  const int q = dmath::detail::reduce_pio2(select(in_range, x, 0.0f), r);
  const float sk = dmath::detail::sin_kernel(r), ck = dmath::detail::cos_kernel(r);
  // Quadrant q: sin = (sk, ck, -sk, -ck)[q], cos = (ck, -sk, -ck, sk)[q]; negation is a sign flip.
  const auto uq = static_cast<std::uint32_t>(q);
  const std::uint32_t odd = mask((uq & 1u) != 0u);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  s = select(in_range, flip_sign(select(odd, ck, sk), (uq & 2u) << 30), nan);
  c = select(in_range, flip_sign(select(odd, sk, ck), ((uq + 1u) & 2u) << 30), nan);
}

/// dmath::exp(x), bit for bit, for every float x (NaN, infinities included).
/// dmath::exp's k < -126 branch is unreachable in float (x >= -87 gives
/// k >= -126), so it has no counterpart here. kBranchy is dmath::exp itself.
template <Form kForm = kTargetForm>
MPPI_VS_LANE_INLINE float exp(float x) {
  if constexpr (kForm == Form::kBranchy) {
    return dmath::exp(x);
  } else {
    const std::uint32_t nan = mask(!(x == x));  // NOLINT(misc-redundant-expression): the NaN test
    const std::uint32_t over = mask(x > dmath::detail::kExpMaxArg<float>);
    const std::uint32_t under = mask(x < dmath::detail::kExpMinArg<float>);
    int k = 0;
    const float p = dmath::detail::exp_kernel(select(nan | over | under, 0.0f, x), k);
    // k = 128 only just below the overflow bound: p 2^127 2, as dmath::exp.
    const int big = static_cast<int>(k > 127);
    const float scaled = p * dmath::detail::pow2i<float>(k - big);
    float e = select(mask(big != 0), scaled * 2.0f, scaled);
    e = select(under, 0.0f, e);
    e = select(over, std::numeric_limits<float>::infinity(), e);
    return select(nan, x, e);
  }
}

/// detail::sinc(x) given sin_x = sin(x).
inline float sinc(float x, float sin_x) {
  return select(mask(abs(x) < detail::small_angle<float>()), detail::sinc_series(x), sin_x / x);
}

/// detail::one_minus_cos_over_sq(x) given cos_x = cos(x).
inline float one_minus_cos_over_sq(float x, float cos_x) {
  return select(mask(abs(x) < detail::small_angle<float>()), detail::one_minus_cos_over_sq_series(x),
                (1.0f - cos_x) / (x * x));
}

/// m[0] v0 + m[1] v1 + m[2] v2 in the order of Eigen's unrolled 3-term sum,
/// a0 + (a1 + a2): one row of a Mat3<float> * Vec3<float> product.
inline float dot3(const float (&m)[3], float v0, float v1, float v2) { return m[0] * v0 + (m[1] * v1 + m[2] * v2); }

namespace impl {
// The coefficients of R = I + sinc_t S + omc S^2 and Lt = I + S/2 + k S^2, S = skew(tu),
// as rotation_from_thetau and interaction_thetau compute them (k only if kWithL).
template <Form kForm, bool kWithL>
MPPI_VS_LANE_INLINE void thetau_coefficients(float theta, float& sinc_t, float& omc, float& k) {
  using mppi_vs::detail::small_angle;
  using mppi_vs::detail::thetau_k_threshold;
  float sin_t, cos_t;
  sincos(theta, sin_t, cos_t);
  if constexpr (kForm == Form::kBranchFree) {
    sinc_t = sinc(theta, sin_t);
    omc = one_minus_cos_over_sq(theta, cos_t);
    if constexpr (kWithL) {
      float sin_h, cos_h;
      sincos(theta / 2.0f, sin_h, cos_h);
      k = select(mask(theta < thetau_k_threshold<float>()), mppi_vs::detail::thetau_k_series(theta),
                 mppi_vs::detail::thetau_k_direct(theta, sinc_t, sinc(theta / 2.0f, sin_h)));
    }
  } else {
    // mppi_vs::detail::sinc and one_minus_cos_over_sq, given sin and cos of theta.
    const bool small = abs(theta) < small_angle<float>();
    sinc_t = small ? mppi_vs::detail::sinc_series(theta) : sin_t / theta;
    omc = small ? mppi_vs::detail::one_minus_cos_over_sq_series(theta) : (1.0f - cos_t) / (theta * theta);
    if constexpr (kWithL)
      k = theta < thetau_k_threshold<float>()
              ? mppi_vs::detail::thetau_k_series(theta)
              : mppi_vs::detail::thetau_k_direct(theta, sinc_t, mppi_vs::detail::sinc(theta / 2.0f));
  }
}

template <Form kForm, bool kWithL>
MPPI_VS_LANE_INLINE void thetau_matrices(float tux, float tuy, float tuz, float (&R)[3][3], float (&Lt)[3][3]) {
  const float theta = dmath::sqrt(tux * tux + (tuy * tuy + tuz * tuz));  // squaredNorm's order
  float sinc_t = 0.0f, omc = 0.0f, k = 0.0f;
  thetau_coefficients<kForm, kWithL>(theta, sinc_t, omc, k);
  const float S[3][3] = {{0.0f, -tuz, tuy}, {tuz, 0.0f, -tux}, {-tuy, tux, 0.0f}};  // skew(tu)
  // Fully unrolled: a loop left inside the lane loop keeps that one scalar.
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i)
#pragma GCC unroll 3
    for (int j = 0; j < 3; ++j) {
      // Eigen rewrites c * (S * S) as (c * S) * S and sums a row by column
      // product as a0 + (a1 + a2); zeros included (0 * x is not folded under IEEE rules).
      const float id = i == j ? 1.0f : 0.0f;
      const float r_ss = (omc * S[i][0]) * S[0][j] + ((omc * S[i][1]) * S[1][j] + (omc * S[i][2]) * S[2][j]);
      R[i][j] = (id + sinc_t * S[i][j]) + r_ss;
      if constexpr (kWithL) {
        const float l_ss = (k * S[i][0]) * S[0][j] + ((k * S[i][1]) * S[1][j] + (k * S[i][2]) * S[2][j]);
        Lt[i][j] = (id + 0.5f * S[i][j]) + l_ss;
      }
    }
}
}  // namespace impl

/// R = rotation_from_thetau(tu) and Lt = interaction_thetau(tu),
/// row-major, for tu = (tux, tuy, tuz) [rad], bit for bit.
template <Form kForm = kTargetForm>
MPPI_VS_LANE_INLINE void thetau_rotation_and_interaction(float tux, float tuy, float tuz, float (&R)[3][3],
                                                         float (&Lt)[3][3]) {
  impl::thetau_matrices<kForm, true>(tux, tuy, tuz, R, Lt);
}

/// R = rotation_from_thetau(tu), row-major, for tu = (tux, tuy, tuz) [rad], bit for bit.
template <Form kForm = kTargetForm>
MPPI_VS_LANE_INLINE void thetau_rotation(float tux, float tuy, float tuz, float (&R)[3][3]) {
  float unused[3][3];
  impl::thetau_matrices<kForm, false>(tux, tuy, tuz, R, unused);
}

}  // namespace mppi_vs::lanes
