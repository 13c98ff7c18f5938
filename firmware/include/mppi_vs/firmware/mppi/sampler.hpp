// How MppiCore (core.hpp) draws the samples of one block of lanes at one
// step: the perturbations du ~ N(0, Sigma_u) from the block's streams, the
// controls v = g(M + du) around the block's group mean M (proposals.hpp),
// and the control cost of eq. 13. Both passes call it in the same order, so
// both see the same noise.
#pragma once

#include "mppi_vs/firmware/mppi/gaussian.hpp"
#include "mppi_vs/firmware/mppi/params.hpp"
#include "mppi_vs/firmware/mppi/proposals.hpp"
#include "mppi_vs/model/lane_math.hpp"

namespace mppi_vs::mppi {

/// Which sample of its block lane l holds (0 .. L - 1, an offset from the
/// block's first sample). With antithetic pairs the pairs' first samples
/// fill the lower half of the lanes in order and their mirrors the upper
/// half (lane m: sample 2 m, lane L / 2 + m: sample 2 m + 1), so that a pair
/// is drawn with two contiguous stores instead of an interleave; otherwise
/// lane l holds sample l. The rollout does not care where a sample sits;
/// what sums over samples (core.hpp) walks them in sample order.
template <int L>
constexpr int block_sample_of_lane(bool antithetic, int l) {
  return !antithetic ? l : (l < L / 2 ? 2 * l : 2 * (l - L / 2) + 1);
}

/// Seeds the streams of block b at control step `step`: lane l draws for
/// sample b L + block_sample_of_lane(l); with antithetic pairs only the
/// lower half draws (the pairs' first samples, b L + 2 m in lane m).
template <int L>
void seed_block_streams(const MppiParams& p, std::uint64_t step, int b, GaussianLanes<L>& g) {
  g.seed(p.seed, step, static_cast<std::uint64_t>(b) * L, p.antithetic ? 2u : 1u);
}

/// The perturbations of block b [m/s, rad/s] in the lanes of
/// block_sample_of_lane, sigma the standard deviations, g seeded by
/// seed_block_streams: the first sample of each group's first block stays at
/// du = 0 if the nominal sample is kept, and with antithetic pairs each
/// second sample mirrors the first. Only the first sample of a pair draws
/// from its stream, so the pairs cost half the draws.
// Forced inline on SIMD targets (lane_math.hpp): called out of line, the
// rollout's noise and controls lose their fusion with the lane loops
// (measured in bench/RESULTS.md).
template <int L>
MPPI_VS_LANE_INLINE void draw_block_noise(const MppiParams& p, const GroupLayout& layout, const float (&sigma)[6],
                                          GaussianLanes<L>& g, int b, float (&du)[6][L]) {
  const bool nominal = p.keep_nominal_sample && b == layout.first_block(layout.group_of_block(b));
  if (p.antithetic) {  // L is even: pairs never straddle blocks
    constexpr int kPairs = L / 2;
    alignas(64) float z[6][kPairs];
    g.template next_pairs_first<kPairs, 3>(z);
    for (int j = 0; j < 6; ++j)
      for (int m = 0; m < kPairs; ++m) {
        const float d = sigma[j] * z[j][m];
        du[j][m] = d;
        du[j][kPairs + m] = -d;
      }
    if (nominal)
      for (int j = 0; j < 6; ++j) {
        du[j][0] = 0.0f;
        du[j][kPairs] = -0.0f;  // the mirror of 0, as the pair's rule gives it
      }
    return;
  }
  alignas(64) float z[6][L];
  g.template next_pairs_first<L, 3>(z);
  for (int j = 0; j < 6; ++j)
    for (int l = 0; l < L; ++l) du[j][l] = sigma[j] * z[j][l];
  if (nominal)
    for (int j = 0; j < 6; ++j) du[j][0] = 0.0f;
}

/// The controls of block b at one step, v = g(M + du) with M = means[group]
/// (plan, ancillary, brake), and the control cost cc of du with nu and
/// R = lambda/2 inv(Sigma) (r = diag R); with kSplit, the mixture's cross
/// terms into split.
template <bool kSplit, int L>
MPPI_VS_LANE_INLINE void draw_block_controls(const MppiParams& p, const GroupLayout& layout, const float (&sigma)[6],
                                             const float (&r)[6], const float* const (&means)[kMaxGroups],
                                             GaussianLanes<L>& g, int b, float (&v)[6][L], float (&cc)[L],
                                             BlockSplit<L>* split) {
  alignas(64) float du[6][L];
  draw_block_noise(p, layout, sigma, g, b, du);
  const int group = layout.group_of_block(b);
  const float* mean = means[group];
  const float k_quad = 0.5f * (1.0f - 1.0f / p.nu);
  // The six components' constants in local arrays and the lanes in the outer
  // loop: written with the components outside, GCC unrolled the lanes and
  // vectorized across the components with shuffles (bench/RESULTS.md).
  float u[6], lo[6], hi[6];
  for (int j = 0; j < 6; ++j) {
    u[j] = mean[j];
    lo[j] = p.u_min(j);
    hi[j] = p.u_max(j);
  }
  for (int l = 0; l < L; ++l) {
    float cost = 0.0f;
    for (int j = 0; j < 6; ++j) {
      const float d = du[j][l], x = u[j] + d;
      v[j][l] = x < lo[j] ? lo[j] : (x > hi[j] ? hi[j] : x);  // g(v) inside the dynamics
      cost += r[j] * (k_quad * d * d + u[j] * d + 0.5f * u[j] * u[j]);
    }
    cc[l] = cost;
  }
  if constexpr (kSplit)
    if (layout.mixed()) split->add_cross_terms(layout, group, means, r, du);
}

}  // namespace mppi_vs::mppi
