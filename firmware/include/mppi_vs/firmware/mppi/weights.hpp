// The MPPI weights, w = exp(-(S - S_min) / lambda), the cost-to-go, and the
// fixed-point sums that make the weighted average exact in any order.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>

#include "mppi_vs/model/lane_math.hpp"
#include "mppi_vs/model/math.hpp"

namespace mppi_vs::mppi {

// e^x for the weights, x = -(S - S_min) / lambda <= 0 (or -inf, or NaN):
// below -87 (and for NaN) the weight is 0. Cody-Waite reduction and a
// degree-7 Taylor polynomial, ~1 ulp. Branch-free where loops run in SIMD
// lanes (the selections as masks: GCC kept ternaries as control flow and left
// the loops scalar); on Cortex-M the ternaries, which the scalar core runs
// cheaper (lane_math.hpp's Form). The same bits either way.
inline float weight_exp(float x) {
  constexpr bool kMasks = lanes::kTargetForm == lanes::Form::kBranchFree;
  const bool zero = !(x >= -87.0f);
  const std::uint32_t zero_mask = lanes::mask(zero);
  const float xc = kMasks ? lanes::select(zero_mask, -87.0f, lanes::select(lanes::mask(x > 0.0f), 0.0f, x))
                          : (zero ? -87.0f : (x > 0.0f ? 0.0f : x));
  const int k = static_cast<int>(xc * 1.44269504088896341f - 0.5f);  // nearest, xc <= 0
  const float kf = static_cast<float>(k);
  const float r = (xc - kf * 0.693145751953125f) - kf * 1.428606765330187045e-06f;
  float p = 1.0f / 5040;
  p = p * r + 1.0f / 720;
  p = p * r + 1.0f / 120;
  p = p * r + 1.0f / 24;
  p = p * r + 1.0f / 6;
  p = p * r + 0.5f;
  p = p * r + 1.0f;
  p = p * r + 1.0f;
  const std::uint32_t bits = static_cast<std::uint32_t>(k + 127) << 23;  // 2^k, k in [-126, 0]
  float scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return kMasks ? lanes::select(zero_mask, 0.0f, p * scale) : (zero ? 0.0f : p * scale);
}

/// A cost as it enters the weights: NaN and infinities become +inf (weight 0).
inline float finite_or_inf(float s) { return dmath::is_finite(s) ? s : std::numeric_limits<float>::infinity(); }

/// How the weights' temperature of the last solve() was found (temperature.hpp).
enum class TemperatureFit : std::uint8_t {
  kFixed = 0,      ///< MppiParams::lambda (no target effective sample size)
  kOnTarget = 1,   ///< the effective sample size meets the target
  kAtMinimum = 2,  ///< the target is met already at lambda_min (e.g. one valid sample suffices)
  kAtMaximum = 3,  ///< not met even at lambda_max (degenerate costs: few valid or nearly tied)
};

/// Diagnostics of the last solve().
struct SolveStats {
  float min_cost = 0.0f;        ///< smallest S_k
  float effective_samples = 0;  ///< (sum w)^2 / sum w^2 (whole-trajectory weights)
  int valid_samples = 0;        ///< samples with a finite cost
  float lambda = 0.0f;          ///< the weights' temperature
  TemperatureFit fit = TemperatureFit::kFixed;
};

/// (sum w)^2 / sum w^2 of w_k = exp(-(S_k - s_min) / lambda), in sample order
/// (deterministic); +inf costs weigh 0. At least one S_k must equal s_min.
template <int K>
float effective_sample_size(const float (&cost)[K], float s_min, float lambda) {
  float sum = 0.0f, sum_sq = 0.0f;
  const float inv_lambda = 1.0f / lambda;
  for (int k = 0; k < K; ++k) {
    const float wk = weight_exp(-(cost[k] - s_min) * inv_lambda);
    sum += wk;
    sum_sq += wk * wk;
  }
  return sum * sum / sum_sq;
}

/// Over the K sample costs S_k (finite, or +inf for an invalid sample, as
/// finite_or_inf gives them): the smallest, how many are finite, and the
/// effective sample size of the whole-trajectory weights
/// w_k = exp(-(S_k - S_min) / lambda). In sample order, so deterministic. If
/// no cost is finite, valid_samples is 0 and the rest is 0 too.
template <int K>
SolveStats whole_trajectory_stats(const float (&cost)[K], float lambda) {
  SolveStats st;
  float s_min = std::numeric_limits<float>::infinity();
  for (int k = 0; k < K; ++k) {
    if (cost[k] < s_min) s_min = cost[k];
    if (cost[k] < std::numeric_limits<float>::infinity()) ++st.valid_samples;
  }
  if (st.valid_samples == 0) return st;
  st.min_cost = s_min;
  st.lambda = lambda;
  st.effective_samples = effective_sample_size(cost, s_min, lambda);
  return st;
}

/// The cost-to-go S_{t,k} from each step t, in place (suffix sums over t).
template <int T, int L>
void cost_to_go(float (&c)[T][L]) {
  alignas(64) float acc[L] = {};
  for (int t = T - 1; t >= 0; --t)
    for (int l = 0; l < L; ++l) {
      acc[l] += c[t][l];
      c[t][l] = acc[l];
    }
}

/// Fixed point with 2^-40 resolution for the exact sums. Every weight is at
/// most 1 and every |du| below 100 x 5.8 (sigma <= 100 by validate(); the
/// Box-Muller radius is below 5.8 as u1 >= 2^-24, gaussian.hpp), so for
/// K <= 4096 the perturbations' sum over all samples stays below 2^22, 2^62
/// in fixed point: no saturation, so the same bits in any order. What that
/// bound leaves out is a block's group term, weight_sum (M - U) (core.hpp),
/// bounded only by the controls; so every value saturates at +-2^22 and
/// every sum at the int64 limits (add_saturated): no overflow whatever
/// validation missed. NaN maps to 0.
inline std::int64_t to_fixed(float x) {
  constexpr float kScale = 0x1.0p40f;
  constexpr float kLimit = 0x1.0p22f;
  if (!(x == x)) return 0;  // NOLINT(misc-redundant-expression): the NaN test
  const float c = x > kLimit ? kLimit : (x < -kLimit ? -kLimit : x);
  return static_cast<std::int64_t>(c * kScale);
}

/// a + b, held at the int64 limits where it would overflow (an add and a
/// branch not taken: the update's inner loop adds seven per block and step).
inline std::int64_t add_saturated(std::int64_t a, std::int64_t b) {
  std::int64_t s;
  if (__builtin_add_overflow(a, b, &s))
    return b > 0 ? std::numeric_limits<std::int64_t>::max() : std::numeric_limits<std::int64_t>::min();
  return s;
}

/// The weighted sums of eq. 13, sum_k w_k du_{t,k} and sum_k w_k, in fixed
/// point, one accumulator per worker: integer addition is exact, so merging
/// the workers gives the same bits for any number of workers and any order.
template <int W, int T>
struct WeightedSums {
  std::int64_t num[W][T][6] = {};
  std::int64_t den[W][T] = {};

  void clear() {
    for (int w = 0; w < W; ++w)
      for (int t = 0; t < T; ++t) {
        den[w][t] = 0;
        for (int j = 0; j < 6; ++j) num[w][t][j] = 0;
      }
  }

  /// Worker w adds one block's float sums at step t (its lanes summed in order).
  void add(int w, int t, float weight_sum, const float (&weighted_du)[6]) {
    den[w][t] = add_saturated(den[w][t], to_fixed(weight_sum));
    for (int j = 0; j < 6; ++j) num[w][t][j] = add_saturated(num[w][t][j], to_fixed(weighted_du[j]));
  }

  /// The update of step t, delta_j = sum w du / sum w over all workers [control
  /// units]; zero if no sample had weight.
  void delta(int t, float (&d)[6]) const {
    std::int64_t total = 0;
    for (int w = 0; w < W; ++w) total = add_saturated(total, den[w][t]);
    for (int j = 0; j < 6; ++j) {
      std::int64_t n = 0;
      for (int w = 0; w < W; ++w) n = add_saturated(n, num[w][t][j]);
      d[j] = total > 0 ? static_cast<float>(static_cast<double>(n) / static_cast<double>(total)) : 0.0f;
    }
  }
};

}  // namespace mppi_vs::mppi
