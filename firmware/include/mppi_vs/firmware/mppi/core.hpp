// The MPPI core (Section III-A, eq. 13): one class template serves every
// scheme; a scheme is a Model (state, dynamics, running cost) plugged in.
//
// Sizes are compile-time: K samples, T horizon steps, W workers at most.
// All storage is inside the object; nothing is allocated. The K x T x 6
// noise is never stored: pass 1 rolls out each block of kLanes samples
// from its own random streams and keeps only the K costs; pass 2
// regenerates the same noise and accumulates the weighted perturbations:
// each block sums its lanes in float, in lane order, then adds that sum to
// one O(T) accumulator per worker in 64-bit fixed point (weights.hpp).
// Integer addition is exact, so the result is the same for any number of
// workers and any order of blocks.
//
// Beyond the paper (MppiParams' defaults; paper_params() turns them off):
// the samples are drawn in groups around the plan, the model's ancillary
// sequence and zero, with the mixture's importance weights (proposals.hpp,
// sampler.hpp), and the weights' temperature is chosen each step for a
// target effective sample size (temperature.hpp).
//
// What a Model provides: model_traits.hpp.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>

#include "mppi_vs/firmware/deadline.hpp"
#include "mppi_vs/firmware/mppi/executor.hpp"
#include "mppi_vs/firmware/mppi/gaussian.hpp"
#include "mppi_vs/firmware/mppi/model_traits.hpp"
#include "mppi_vs/firmware/mppi/params.hpp"
#include "mppi_vs/firmware/mppi/proposals.hpp"
#include "mppi_vs/firmware/mppi/response_model.hpp"
#include "mppi_vs/firmware/mppi/sampler.hpp"
#include "mppi_vs/firmware/mppi/temperature.hpp"
#include "mppi_vs/firmware/mppi/weights.hpp"

namespace mppi_vs::mppi {

template <class Model, int K, int T, int W = 1, int kLanes = 16>
class MppiCore {
  static_assert(K >= 1 && T >= 1 && W >= 1, "MppiCore: K, T and W must be positive");
  static_assert(K <= 4096, "MppiCore: the fixed-point sums are sized for K <= 4096 (weights.hpp)");
  static_assert(kLanes >= 2 && kLanes <= 64 && kLanes % 2 == 0, "MppiCore: lanes out of range or odd");

 public:
  static constexpr int kStateDim = Model::kStateDim;
  static constexpr int kSamples = K;
  static constexpr int kHorizon = T;
  static constexpr int kBlocks = (K + kLanes - 1) / kLanes;
  using StateVector = float[kStateDim];

  Status configure(const MppiParams& params, const Model& model) {
    const Status valid = validate(params);
    configured_ = false;
    if (valid != Status::kOk) return valid;
    if (!make_group_layout(K, kLanes, params.ancillary_fraction, params.brake_fraction, ModelHasAncillary<Model>::value,
                           layout_))
      return Status::kInvalidParameter;
    configured_ = true;
    params_ = params;
    model_ = model;
    if constexpr (ModelHasAncillary<Model>::value) bound_by(model_.ancillary, params);
    for (int l = 0; l < kLanes; ++l) {
      lane_sample_[l] = block_sample_of_lane<kLanes>(params.antithetic, l);
      sample_lane_[lane_sample_[l]] = l;
    }
    for (int j = 0; j < 6; ++j) {
      sigma_[j] = dmath::sqrt(params.sigma2(j));
      r_[j] = 0.5f * params.lambda / control_cost_variance(params, j);  // R = lambda/2 inv(Sigma_u)
    }
    response_ = ResponseModel::of(params);
    reset();
    return Status::kOk;
  }

  /// The twist the robot executes now [m/s, rad/s] (its odometry): where the
  /// rollouts of a model of the robot's response (MppiParams::lag_s) start.
  void set_executed_twist(const Vec6<float>& v) {
    for (int j = 0; j < 6; ++j) executed_[j] = dmath::is_finite(v(j)) ? v(j) : 0.0f;
  }

  /// Zero control sequence, step counter back to 0.
  void reset() {
    std::memset(u_, 0, sizeof u_);  // all-zero bits: 0.0f
    std::memset(executed_, 0, sizeof executed_);
    smoother_.reset();
    step_ = 0;
  }

  /// One MPPI iteration from the current state x0: updates the sequence by
  /// eq. 13, writes the first control g(u_0) [m/s, rad/s] to u0, then shifts
  /// the sequence (warm start). On failure u0 is zero. If the deadline expires
  /// (polled before each block of samples) the update is dropped and u0 is
  /// the plan made last period for this one (the shifted sequence's first
  /// entry, within the bounds), with kDeadlineOverrun.
  template <class Executor>
  Status solve(const StateVector& x0, Vec6<float>& u0, Executor& executor,
               const Deadline& deadline = Deadline::none()) {
    u0.setZero();
    if (!configured_) return Status::kInvalidParameter;
    if (executor.workers() > W || executor.workers() < 1) return Status::kTooManyWorkers;
    for (int i = 0; i < kStateDim; ++i)
      if (!dmath::is_finite(x0[i])) return Status::kNonFiniteInput;
    clear_accumulators();
    if (layout_.alpha[kAncillaryGroup] > 0.0f) ancillary_within_bounds<T>(model_, x0, params_, anc_);
    if (!run_until_deadline(executor, kBlocks, deadline, skipped_, [&](int b, int w) { rollout_block(x0, b, w); }))
      return overrun(u0);
    if (!compute_weights()) {
      ++step_;
      return Status::kNoValidSample;
    }
    if (!run_until_deadline(executor, kBlocks, deadline, skipped_, [&](int b, int w) { accumulate_block(x0, b, w); }))
      return overrun(u0);
    apply_update();
    if (params_.smoothing == Smoothing::kSavitzkyGolay9)
      smoother_.smooth(u_, params_.u_min.data(), params_.u_max.data());
    emit_and_shift(u0);
    return Status::kOk;
  }
  Status solve(const StateVector& x0, Vec6<float>& u0) {
    SerialExecutor serial;
    return solve(x0, u0, serial);
  }

  const SolveStats& stats() const { return stats_; }
  const MppiParams& params() const { return params_; }
  const Model& model() const { return model_; }
  /// The model for its per-period inputs (the joints: observe_joints); what
  /// configure() checked of it is not to be changed through this.
  Model& model_inputs() { return model_; }
  /// The nominal control u_t [m/s, rad/s] (after the last shift).
  float control(int t, int j) const { return u_[t][j]; }

 private:
  static float clamp(float x, float lo, float hi) { return x < lo ? lo : (x > hi ? hi : x); }

  // The fallback of an overrun: last period's plan for now, then the shift.
  Status overrun(Vec6<float>& u0) {
    emit_and_shift(u0);
    return Status::kDeadlineOverrun;
  }

  // u_0 becomes the command (and the smoother's history); then the warm start.
  void emit_and_shift(Vec6<float>& u0) {
    for (int j = 0; j < 6; ++j) u0(j) = clamp(u_[0][j], params_.u_min(j), params_.u_max(j));
    smoother_.push(u_[0]);
    shift();
    ++step_;
  }

  void clear_accumulators() {
    sums_.clear();
    for (int w = 0; w < W; ++w)
      for (int t = 0; t < T; ++t) ctg_min_[w][t] = std::numeric_limits<float>::infinity();
  }

  // The mean the samples of group g are drawn around at step t.
  const float* group_mean(int g, int t) const {
    return g == kPlanGroup ? u_[t] : (g == kAncillaryGroup ? anc_[t] : kZeroControl);
  }

  void draw_noise(GaussianLanes<kLanes>& g, int b, float (&du)[6][kLanes]) const {
    draw_block_noise(params_, layout_, sigma_, g, b, du);
  }
  template <bool kSplit>
  void draw_controls(GaussianLanes<kLanes>& g, int b, int t, float (&v)[6][kLanes], float (&cc)[kLanes],
                     BlockSplit<kLanes>* split) const {
    draw_block_controls<kSplit>(params_, layout_, sigma_, r_, {u_[t], anc_[t], kZeroControl}, g, b, v, cc, split);
  }

  // Rolls the block out. total[l] receives S_k = dt * sum_t running cost; if
  // per_step is given (cost-to-go weighting), per_step[t][l] receives the
  // step's own term; with kSplit, split receives its sums (a compile-time
  // choice, so that the paper's rollout keeps its loops). Whole-trajectory weighting stores
  // nothing per step. The cost at x_t+1 comes before the step out of it, so
  // that a model may fuse the two (ModelFusesCostAndStep); the noise is drawn
  // in step order.
  template <bool kSplit>
  void simulate_block(const StateVector& x0, int b, float (*per_step)[kLanes], float (&total)[kLanes],
                      BlockSplit<kLanes>* split) const {
    GaussianLanes<kLanes> g;
    seed_block_streams(params_, step_, b, g);
    alignas(64) float x[kStateDim][kLanes];
    for (int i = 0; i < kStateDim; ++i)
      for (int l = 0; l < kLanes; ++l) x[i][l] = x0[i];
    for (int l = 0; l < kLanes; ++l) total[l] = 0.0f;
    alignas(64) float v[6][kLanes];
    alignas(64) float executed[6][kLanes];  // with a response model: the twist each sample's robot executes
    const bool response = params_.models_response();
    if (response)
      for (int j = 0; j < 6; ++j)
        for (int l = 0; l < kLanes; ++l) executed[j][l] = executed_[j];
    alignas(64) float cc[2][kLanes];  // the control costs of steps t - 1 and t, at (t - 1) & 1 and t & 1
    // split's sums in locals, copied back at the end: through split, GCC
    // multiplied lane by lane and repacked (a store could alias its inputs).
    alignas(64) float state_sum[kLanes], control_sum[kLanes];
    if constexpr (kSplit)
      for (int l = 0; l < kLanes; ++l) {
        state_sum[l] = split->state[l];
        control_sum[l] = split->control[l];
      }
    // Pass t evaluates the cost at x_t (t >= 1), then steps out of it (t < T):
    // one call site each, so that the inlined model code is not duplicated.
    for (int t = 0; t <= T; ++t) {
      const bool has_cost = t > 0, has_step = t < T;
      if (has_step) draw_controls<kSplit>(g, b, t, v, cc[t & 1], split);
      if (has_step && response) response_.template step<kLanes>(v, executed);
      const float(&moved_by)[6][kLanes] = response ? executed : v;
      alignas(64) float q[kLanes] = {};  // written when has_cost; zeroed for GCC's flow analysis
      if constexpr (ModelFusesCostAndStep<Model>::value) {
        if (has_cost && has_step) {
          model_.template cost_then_step<kLanes>(x, q, moved_by, params_.dt);
        } else if (has_step) {
          model_.template step<kLanes>(x, moved_by, params_.dt);
        } else {
          model_.template cost<kLanes>(x, q);
        }
      } else {
        if (has_cost) model_.template cost<kLanes>(x, q);
        if (has_step) model_.template step<kLanes>(x, moved_by, params_.dt);
      }
      if (!has_cost) continue;
      const float dt = params_.dt;
      const float(&c_prev)[kLanes] = cc[(t - 1) & 1];
      for (int l = 0; l < kLanes; ++l) {
        const float c = dt * (q[l] + c_prev[l]);
        total[l] += c;
        if (per_step) per_step[t - 1][l] = c;
      }
      if constexpr (kSplit)
        for (int l = 0; l < kLanes; ++l) {
          state_sum[l] += dt * q[l];
          control_sum[l] += dt * c_prev[l];
        }
    }
    if constexpr (kSplit)
      for (int l = 0; l < kLanes; ++l) {
        split->state[l] = state_sum[l];
        split->control[l] = control_sum[l];
      }
  }

  void rollout_block(const StateVector& x0, int b, int w) {
    const bool ctg = params_.weighting == Weighting::kCostToGo;
    const bool split_costs = params_.ess_fraction > 0.0f || layout_.mixed();
    alignas(64) float total[kLanes];
    BlockSplit<kLanes> split;
    if (split_costs)
      simulate_block<true>(x0, b, nullptr, total, &split);  // whole-trajectory weighting (validate())
    else
      simulate_block<false>(x0, b, ctg ? scratch_[w] : nullptr, total, nullptr);
    for (int l = 0; l < kLanes; ++l) {
      const int k = b * kLanes + lane_sample_[l];
      if (k >= K) continue;  // the last block may be partial
      cost_[k] = finite_or_inf(total[l]);
      if (!split_costs) continue;
      float correction = 0.0f;
      if (layout_.mixed()) {
        correction = split.correction(layout_, layout_.group_of_block(b), l, params_.dt, params_.nu, params_.lambda);
        cost_[k] = finite_or_inf(total[l] + correction);
      }
      state_cost_[k] = split.state[l];
      log_ratio_[k] = (split.control[l] + correction) / params_.lambda;
    }
    if (!ctg) return;
    cost_to_go<T, kLanes>(scratch_[w]);
    for (int t = 0; t < T; ++t)
      for (int l = 0; l < kLanes; ++l) {
        if (b * kLanes + lane_sample_[l] >= K) continue;
        const float s = finite_or_inf(scratch_[w][t][l]);
        if (s < ctg_min_[w][t]) ctg_min_[w][t] = s;
      }
  }

  // The statistics of the sample costs and each step's minimum cost (the
  // cost-to-go's, or S_min for whole trajectories); with a target ESS, the
  // temperature and the exponents of the weights. False if no sample is
  // finite.
  bool compute_weights() {
    stats_ = whole_trajectory_stats(cost_, params_.lambda);
    if (stats_.valid_samples == 0) return false;
    for (int t = 0; t < T; ++t) {
      float m = ctg_min_[0][t];
      for (int w = 1; w < W; ++w) m = ctg_min_[w][t] < m ? ctg_min_[w][t] : m;
      min_[t] = params_.weighting == Weighting::kCostToGo ? m : stats_.min_cost;
    }
    if (params_.ess_fraction > 0.0f) {
      const TemperatureChoice c =
          fit_temperature(state_cost_, log_ratio_, stats_.valid_samples, params_.ess_fraction, params_.lambda_min,
                          params_.lambda_max, exponent_, stats_.effective_samples);
      stats_.lambda = c.lambda;
      stats_.fit = c.fit;
    }
    return true;
  }

  void accumulate_block(const StateVector& x0, int b, int w) {
    float(&c)[T][kLanes] = scratch_[w];
    if (params_.weighting == Weighting::kCostToGo) {
      alignas(64) float total[kLanes];
      simulate_block<false>(x0, b, c, total, nullptr);  // the same rollout again: the same bits
      cost_to_go<T, kLanes>(c);
    }
    GaussianLanes<kLanes> g;
    seed_block_streams(params_, step_, b, g);
    const float inv_lambda = 1.0f / params_.lambda;
    const bool adaptive = params_.ess_fraction > 0.0f;
    const int group = layout_.group_of_block(b);
    alignas(64) float weight[kLanes] = {};
    float weight_sum = 0.0f;
    for (int t = 0; t < T; ++t) {
      alignas(64) float du[6][kLanes];
      draw_noise(g, b, du);
      if (t == 0 || params_.weighting == Weighting::kCostToGo) {
        weight_sum = 0.0f;
        for (int l = 0; l < kLanes; ++l) {
          const int k = b * kLanes + lane_sample_[l];
          const float s = k >= K ? std::numeric_limits<float>::infinity()
                                 : (params_.weighting == Weighting::kCostToGo ? finite_or_inf(c[t][l]) : cost_[k]);
          weight[l] = adaptive ? (k >= K ? 0.0f : weight_exp(-exponent_[k])) : weight_exp(-(s - min_[t]) * inv_lambda);
        }
        for (int i = 0; i < kLanes; ++i) weight_sum += weight[sample_lane_[i]];
      }
      // The block's sums in sample order (fixed, so deterministic), then one
      // exact fixed-point addition per block. The products run across the
      // lanes; the six sums run side by side as scalar chains (written as
      // one loop over the lanes per component, GCC transposed the products
      // with shuffles: slower, bench/RESULTS.md).
      alignas(64) float product[6][kLanes];
      for (int j = 0; j < 6; ++j)
        for (int l = 0; l < kLanes; ++l) product[j][l] = weight[l] * du[j][l];
      float block_sum[6] = {};
#pragma GCC unroll 1
      for (int i = 0; i < kLanes; ++i) {
        const int l = sample_lane_[i];
        for (int j = 0; j < 6; ++j) block_sum[j] += product[j][l];
      }
      if (group != kPlanGroup) {  // V - U = (M - U) + du
        const float* mean = group_mean(group, t);
        for (int j = 0; j < 6; ++j) block_sum[j] += weight_sum * (mean[j] - u_[t][j]);
      }
      sums_.add(w, t, weight_sum, block_sum);
    }
  }

  void apply_update() {
    for (int t = 0; t < T; ++t) {
      float delta[6];
      sums_.delta(t, delta);
      for (int j = 0; j < 6; ++j) u_[t][j] = clamp(u_[t][j] + delta[j], params_.u_min(j), params_.u_max(j));
    }
  }

  void shift() {
    for (int t = 0; t + 1 < T; ++t)
      for (int j = 0; j < 6; ++j) u_[t][j] = u_[t + 1][j];
    for (int j = 0; j < 6; ++j) u_[T - 1][j] = 0.0f;
  }

  MppiParams params_;
  Model model_;
  bool configured_ = false;
  std::uint64_t step_ = 0;
  float sigma_[6] = {}, r_[6] = {};  // std of du [m/s, rad/s], diag(R) of the control cost
  ResponseModel response_;
  float executed_[6] = {};  // the robot's executed twist at the start [m/s, rad/s]
  float u_[T][6] = {};
  SavitzkyGolay9 smoother_;
  bool skipped_[W] = {};
  // Lane l of a block holds sample lane_sample_[l] of it (block_sample_of_lane), sample i sits in lane sample_lane_[i].
  int lane_sample_[kLanes] = {}, sample_lane_[kLanes] = {};
  float cost_[K] = {};
  float state_cost_[K] = {};  // dt sum q, when the temperature adapts or groups mix
  float log_ratio_[K] = {};   // the control cost (with the mixture correction) / lambda
  float exponent_[K] = {};    // the adapted weights are exp(-exponent_)
  GroupLayout layout_;
  float anc_[T][6] = {};  // the ancillary sequence of this step [m/s, rad/s]
  static constexpr float kZeroControl[6] = {};
  float min_[T] = {};
  float ctg_min_[W][T] = {};
  WeightedSums<W, T> sums_;
  alignas(64) float scratch_[W][T][kLanes] = {};
  SolveStats stats_;
};

}  // namespace mppi_vs::mppi
