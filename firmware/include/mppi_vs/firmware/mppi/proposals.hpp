// Proposal groups (beyond the paper; after Trevisan and Alonso-Mora,
// "Biased-MPPI", 2024): the K samples are drawn around up to three means
// instead of one, in whole blocks of lanes:
//   group 0, the previous plan U (the paper's sampler),
//   group 1, the model's ancillary sequence A (its classical law rolled out
//            in the prediction model over the horizon),
//   group 2, the zero sequence (brake).
// A sample of group i is V = M_i + du with du ~ N(0, Sigma_u).
//
// The weights stay the path-integral estimate: w ~ exp(-S/lambda) p(V) /
// q(V), with p the base distribution of eq. 13 and q the proposal actually
// sampled. For one group that ratio is the paper's control cost, whose part
// that depends on the proposal is -g_i, g_j = dt sum_t r (V_t - M_j,t)^2 /
// (2 nu) (r = diag R [cost units]). For the mixture q = sum_j alpha_j q_j
// (alpha_j the share of samples in group j: the balance heuristic of
// multiple importance sampling), -g_i becomes lambda log sum_j alpha_j
// exp(-g_j / lambda), that is, the control cost of eq. 13 plus
//   lambda log sum_j alpha_j exp(-(g_j - g_i) / lambda),
//   g_j - g_i = dt sum_t r (du_t D_ij,t + D_ij,t^2 / 2) / nu, D_ij = M_i - M_j,
// the correction below. The update is then sum_k w_k (V_k - U) / sum_k w_k:
// the block's mean offset M_i - U plus its perturbations.
#pragma once

#include "mppi_vs/firmware/mppi/model_traits.hpp"
#include "mppi_vs/firmware/mppi/params.hpp"
#include "mppi_vs/firmware/mppi/weights.hpp"
#include "mppi_vs/firmware/saturation.hpp"
#include "mppi_vs/model/afma6.hpp"
#include "mppi_vs/model/lane_math.hpp"

namespace mppi_vs::mppi {

/// A model's ancillary law, as the classical laws command: the twist
/// -gain x [m/s, rad/s] for the law's least-squares step x (pinv(L) e, or
/// the PBVS error), scaled into the robot's bounds.
struct AncillaryLaw {
  float gain = 0.5f;  ///< lambda_s [1/s], Test 6's
  /// [m/s], [rad/s]: the Afma6's; a controller with tighter g(v) bounds
  /// sets those, or the clamp turns the law's twist.
  float v_max = afma6::kMaxTranslationSpeed<float>, w_max = afma6::kMaxRotationSpeed<float>;
  void command(const float (&x)[6], float (&v)[6][1]) const {
    Vec6<float> tw;
    for (int c = 0; c < 6; ++c) tw(c) = -gain * x[c];
    tw = saturate_twist_scaled<float>(tw, v_max, w_max);
    for (int c = 0; c < 6; ++c) v[c][0] = tw(c);
  }
};

/// The law's twist bounds tightened to the g(v) bounds of p, where those are
/// tighter: the smallest |u_min|, u_max of the translation and of the
/// rotation components. The law then scales its twist into the bounds the
/// rollouts clamp to, so the clamp never turns it (nor does the rollout of
/// the law leave the sequence it returns).
inline void bound_by(AncillaryLaw& law, const MppiParams& p) {
  for (int j = 0; j < 6; ++j) {
    float& bound = j < 3 ? law.v_max : law.w_max;
    const float lo = -p.u_min(j), hi = p.u_max(j);
    if (lo < bound) bound = lo;
    if (hi < bound) bound = hi;
  }
}

/// Rolls a model's law out in the model: u[t] = law(x_t), x_t+1 = step(x_t,
/// u[t]); law(x, v) returns false (v zero) where it cannot command, and the
/// rest of the sequence is then zero.
template <class Model, int T, class Law>
void roll_out_law(const Model& model, const float (&x0)[Model::kStateDim], float dt, float (&u)[T][6], Law law) {
  float x[Model::kStateDim][1];
  for (int i = 0; i < Model::kStateDim; ++i) x[i][0] = x0[i];
  bool ok = true;
  for (int t = 0; t < T; ++t) {
    float v[6][1] = {};
    if (ok) ok = law(x, v);
    for (int j = 0; j < 6; ++j) u[t][j] = v[j][0];
    if (ok) model.template step<1>(x, v, dt);
  }
}

inline constexpr int kMaxGroups = 3;
enum ProposalGroup : int { kPlanGroup = 0, kAncillaryGroup = 1, kBrakeGroup = 2 };

/// Which blocks belong to which group: [0, end[0]) plan, [end[0], end[1])
/// ancillary, [end[1], end[2]) brake.
struct GroupLayout {
  int end[kMaxGroups] = {0, 0, 0};
  float alpha[kMaxGroups] = {1.0f, 0.0f, 0.0f};  ///< share of the samples in each group

  int group_of_block(int b) const { return b < end[0] ? 0 : (b < end[1] ? 1 : 2); }
  int first_block(int g) const { return g == 0 ? 0 : end[g - 1]; }
  bool mixed() const { return end[0] < end[2]; }
};

/// The blocks of each group from the shares in params (each non-zero share
/// at least one block); false if the plan would be left without a block.
/// Samples are counted exactly (the last block may be partial).
inline bool make_group_layout(int samples, int lanes, float ancillary_fraction, float brake_fraction,
                              bool has_ancillary, GroupLayout& out) {
  const int blocks = (samples + lanes - 1) / lanes;
  auto blocks_of = [blocks](float f) {
    if (!(f > 0.0f)) return 0;
    const float x = f * static_cast<float>(blocks);  // >= 0: round half up, explicitly
    int n = static_cast<int>(x);
    if (x - static_cast<float>(n) >= 0.5f) ++n;
    return n < 1 ? 1 : n;
  };
  const int n_anc = has_ancillary ? blocks_of(ancillary_fraction) : 0;
  const int n_brake = blocks_of(brake_fraction);
  if (ancillary_fraction > 0.0f && !has_ancillary) return false;
  if (n_anc + n_brake >= blocks) return false;
  out.end[0] = blocks - n_anc - n_brake;
  out.end[1] = out.end[0] + n_anc;
  out.end[2] = blocks;
  for (int g = 0; g < kMaxGroups; ++g) {
    const int first = out.first_block(g) * lanes;
    int last = out.end[g] * lanes;
    last = last > samples ? samples : last;
    out.alpha[g] = static_cast<float>(last - first) / static_cast<float>(samples);
  }
  return true;
}

/// The mixture correction of one sample of group i [cost units]:
/// lambda log sum_j alpha_j exp(-h_j / lambda), h_i = 0, h_j = g_j - g_i
/// for the other groups with alpha_j > 0. Uses the project's exp and log.
inline float mixture_correction(const GroupLayout& layout, int i, const float (&h)[kMaxGroups], float lambda) {
  float m = 0.0f;  // the smallest h (h_i = 0), for a stable log-sum-exp
  for (int j = 0; j < kMaxGroups; ++j)
    if (j != i && layout.alpha[j] > 0.0f && h[j] < m) m = h[j];
  float sum = 0.0f;
  const float inv_lambda = 1.0f / lambda;
  for (int j = 0; j < kMaxGroups; ++j) {
    if (layout.alpha[j] <= 0.0f) continue;
    const float hj = j == i ? 0.0f : h[j];
    sum += layout.alpha[j] * weight_exp(-(hj - m) * inv_lambda);
  }
  return lambda * (dmath::log(sum) - m * inv_lambda);
}

/// What the rollout of one block keeps beyond S_k when the temperature adapts
/// or groups mix: dt sum q and dt sum cc apart [cost units], and the sums of
/// the mixture correction, cross[j][l] = sum_t r du D_ij and square[j] =
/// sum_t r D_ij^2 for the other groups j.
template <int L>
struct BlockSplit {
  alignas(64) float state[L] = {};
  alignas(64) float control[L] = {};
  alignas(64) float cross[kMaxGroups][L] = {};
  float square[kMaxGroups] = {};

  /// Step t of a block of group i: its perturbations du and each group's mean
  /// M_j,t (plan, ancillary, brake); r = diag R.
  MPPI_VS_LANE_INLINE void add_cross_terms(const GroupLayout& layout, int i, const float* const (&means)[kMaxGroups],
                                           const float (&r)[6], const float (&du)[6][L]) {
    for (int o = 0; o < kMaxGroups; ++o) {
      if (o == i || layout.alpha[o] <= 0.0f) continue;
      float rd[6];
      for (int j = 0; j < 6; ++j) {
        const float d = means[i][j] - means[o][j];
        rd[j] = r[j] * d;
        square[o] += rd[j] * d;
      }
      // The lanes outside, each lane's sum over j in order (the same bits as
      // adding component by component): with the components outside, GCC
      // vectorized across them and transposed du with shuffles.
      for (int l = 0; l < L; ++l) {
        float c = cross[o][l];
        for (int j = 0; j < 6; ++j) c += rd[j] * du[j][l];
        cross[o][l] = c;
      }
    }
  }

  /// Lane l's mixture correction (mixture_correction) [cost units].
  float correction(const GroupLayout& layout, int i, int l, float dt, float nu, float lambda) const {
    float h[kMaxGroups];
    for (int o = 0; o < kMaxGroups; ++o) h[o] = dt * (cross[o][l] + 0.5f * square[o]) / nu;
    return mixture_correction(layout, i, h, lambda);
  }
};

/// The model's ancillary sequence from x0 [m/s, rad/s], non-finite entries
/// zeroed, within the bounds g(v) of p. Models without one leave it as is.
template <int T, class Model>
void ancillary_within_bounds(const Model& model, const float (&x0)[Model::kStateDim], const MppiParams& p,
                             float (&u)[T][6]) {
  if constexpr (ModelHasAncillary<Model>::value) {
    model.template ancillary_sequence<T>(x0, p.dt, u);
    for (int t = 0; t < T; ++t)
      for (int j = 0; j < 6; ++j) {
        const float x = dmath::is_finite(u[t][j]) ? u[t][j] : 0.0f;
        u[t][j] = x < p.u_min(j) ? p.u_min(j) : (x > p.u_max(j) ? p.u_max(j) : x);
      }
  } else {
    static_cast<void>(model);
    static_cast<void>(x0);
    static_cast<void>(p);
  }
}

}  // namespace mppi_vs::mppi
