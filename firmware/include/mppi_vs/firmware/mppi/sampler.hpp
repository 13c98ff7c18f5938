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

/// The perturbations of block b [m/s, rad/s], sigma the standard deviations:
/// lane 0 of each group's first block stays at du = 0 if the nominal sample
/// is kept, and with antithetic pairs every odd lane mirrors the lane before
/// it (its own stream is drawn, unused).
// Forced inline on SIMD targets (lane_math.hpp): called out of line, the
// rollout's noise and controls lose their fusion with the lane loops (the
// 2000 x 175 step took 1.4x as long).
template <int L>
MPPI_VS_LANE_INLINE void draw_block_noise(const MppiParams& p, const GroupLayout& layout, const float (&sigma)[6],
                                          GaussianLanes<L>& g, int b, float (&du)[6][L]) {
  alignas(64) float z[6][L];
  g.next_pair(z[0], z[1]);
  g.next_pair(z[2], z[3]);
  g.next_pair(z[4], z[5]);
  for (int j = 0; j < 6; ++j)
    for (int l = 0; l < L; ++l) du[j][l] = sigma[j] * z[j][l];
  if (p.keep_nominal_sample && b == layout.first_block(layout.group_of_block(b)))
    for (int j = 0; j < 6; ++j) du[j][0] = 0.0f;
  if (p.antithetic)  // L is even: pairs never straddle blocks
    for (int j = 0; j < 6; ++j)
      for (int l = 1; l < L; l += 2) du[j][l] = -du[j][l - 1];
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
  for (int l = 0; l < L; ++l) cc[l] = 0.0f;
  for (int j = 0; j < 6; ++j) {
    const float u = mean[j], lo = p.u_min(j), hi = p.u_max(j), rj = r[j];
    for (int l = 0; l < L; ++l) {
      const float x = u + du[j][l];
      v[j][l] = x < lo ? lo : (x > hi ? hi : x);  // g(v) inside the dynamics
      cc[l] += rj * (k_quad * du[j][l] * du[j][l] + u * du[j][l] + 0.5f * u * u);
    }
  }
  if constexpr (kSplit)
    if (layout.mixed()) split->add_cross_terms(layout, group, means, r, du);
}

}  // namespace mppi_vs::mppi
