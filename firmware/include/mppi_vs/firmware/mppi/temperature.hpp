// Adaptive temperature (beyond the paper): each step, the temperature lambda
// of the weights at which the effective sample size ESS = (sum w)^2 / sum w^2
// reaches a share gamma of the valid samples, as adaptive tempering in
// sequential Monte Carlo chooses its next temperature. A fixed lambda does not
// carry across sample counts, horizons or cost scales (S grows with T, the
// spread of the best costs shrinks with K); a target ESS does.
//
// The weight of sample k is w_k = exp(-S_k / lambda - C_k): S_k the state
// cost dt sum q [cost units], C_k the control cost of eq. 13 divided by the
// lambda it was computed with. C_k is the log of the importance ratio q/p
// (proposals.hpp), which does not depend on the temperature, so eq. 13 at
// any lambda is the same estimate with the state cost tempered.
//
// With C constant, ESS is non-decreasing in lambda (log ESS is the Renyi-2
// entropy of a Gibbs distribution, 2 log Z(b) - log Z(2b) with b = 1/lambda,
// whose derivative in b is -2 (<S>_b - <S>_2b) <= 0); the control term tilts
// that only slightly. The bisection keeps ESS(lo) < target <= ESS(hi) either
// way and returns hi. It halves [lo, hi] by the geometric mean (products and
// IEEE square roots: the same bits on every target) a fixed number of times,
// so it is bounded in time.
#pragma once

#include <limits>

#include "mppi_vs/firmware/mppi/weights.hpp"

namespace mppi_vs::mppi {

struct TemperatureChoice {
  float lambda = 0.0f;
  TemperatureFit fit = TemperatureFit::kFixed;
};

/// Halvings of the bisection: with lambda_max / lambda_min = 1e10 the result
/// is within a factor 1 + 3e-5 of the root (2^(log2(1e10) / 2^20)).
inline constexpr int kTemperatureBisections = 20;

// The bisection evaluates the ESS about 22 times per control step over all K
// samples. Each pass computes per sample first, in loops the compiler runs
// across SIMD lanes, and only then reduces in sample order: written as one
// loop, the in-order sums kept the exponentials scalar too (a third of a
// default-profile step's scalar instructions). The same operations in the
// same order, so the same bits.

/// z_k = S_k / lambda + C_k and its minimum; +inf (or NaN) costs give +inf.
template <int K>
float tempered_exponents(const float (&state)[K], const float (&control)[K], float lambda, float (&z)[K]) {
  const float inv_lambda = 1.0f / lambda;
  for (int k = 0; k < K; ++k) z[k] = finite_or_inf(state[k] * inv_lambda + control[k]);
  float z_min = std::numeric_limits<float>::infinity();
  for (int k = 0; k < K; ++k) z_min = z[k] < z_min ? z[k] : z_min;
  return z_min;
}

/// ESS of w_k = exp(-(z_k - z_min)), summed in sample order (deterministic).
template <int K>
float tempered_ess(const float (&z)[K], float z_min) {
  constexpr int kChunk = 64;  // weights computed side by side, then summed in order
  float sum = 0.0f, sum_sq = 0.0f;
  for (int k0 = 0; k0 < K; k0 += kChunk) {
    const int n = K - k0 < kChunk ? K - k0 : kChunk;
    alignas(64) float w[kChunk];
    for (int i = 0; i < n; ++i) w[i] = weight_exp(-(z[k0 + i] - z_min));
    for (int i = 0; i < n; ++i) {
      sum += w[i];
      sum_sq += w[i] * w[i];
    }
  }
  return sum * sum / sum_sq;
}

/// The lambda in [lambda_min, lambda_max] at which ESS first reaches gamma *
/// valid_samples (to the bisection's resolution); z receives the exponents
/// z_k - min z at that lambda (the weights are exp(-z_k)), and ess the ESS.
/// kAtMinimum: met at lambda_min already; kAtMaximum: not met at lambda_max
/// (few valid samples, or costs nearly tied), which is then used. Needs at
/// least one finite S_k + C_k.
template <int K>
TemperatureChoice fit_temperature(const float (&state)[K], const float (&control)[K], int valid_samples, float gamma,
                                  float lambda_min, float lambda_max, float (&z)[K], float& ess) {
  const float target = gamma * static_cast<float>(valid_samples);
  auto ess_at = [&](float lambda) {
    const float z_min = tempered_exponents(state, control, lambda, z);
    return tempered_ess(z, z_min);
  };
  TemperatureChoice c{lambda_min, TemperatureFit::kAtMinimum};
  if (!(ess_at(lambda_min) >= target)) {
    c = {lambda_max, TemperatureFit::kAtMaximum};
    if (ess_at(lambda_max) >= target) {
      float lo = lambda_min, hi = lambda_max;  // ESS(lo) < target <= ESS(hi)
      for (int i = 0; i < kTemperatureBisections; ++i) {
        const float mid = dmath::sqrt(lo) * dmath::sqrt(hi);  // not sqrt(lo * hi): no overflow
        if (ess_at(mid) >= target)
          hi = mid;
        else
          lo = mid;
      }
      c = {hi, TemperatureFit::kOnTarget};
    }
  }
  const float z_min = tempered_exponents(state, control, c.lambda, z);
  for (int k = 0; k < K; ++k) z[k] -= z_min;
  ess = tempered_ess(z, 0.0f);
  return c;
}

}  // namespace mppi_vs::mppi
