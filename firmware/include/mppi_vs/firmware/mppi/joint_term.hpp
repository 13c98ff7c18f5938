// The joint-limit term every MPPI model can carry (its Sec. IV-C proposes it;
// off in the paper's tests): the six joints ride along in the rollout state,
// predicted by q_dot = M v_c with M = pinv(eJe) eVc linearized at the joints
// measured this period, and a step with a joint beyond its limits less a
// margin (or beyond the reading, where the reading is inside the margin)
// costs `cost` more. A model holds one JointLimitTerm, reserves six
// state rows for it from kRow0 on, and calls start / step / add_cost from its
// own make_state / step / cost, after its own work (so that a model with the
// term off keeps its bits).
#pragma once

#include <cstdint>
#include <limits>

#include "mppi_vs/firmware/status.hpp"
#include "mppi_vs/model/afma6.hpp"
#include "mppi_vs/model/lane_math.hpp"

namespace mppi_vs::mppi {

struct JointLimitTerm {
  static constexpr int kRows = 6;
  static constexpr float kNoReading = std::numeric_limits<float>::quiet_NaN();
  /// How far beyond the bounds a reading may lie [m, rad]: the bounds are the
  /// limits less a margin, and a robot on its limit is inside.
  static constexpr double kSlack = 0.1;

  bool enabled = false;
  float cost = 1e7f;                 ///< added once per step with a joint beyond a bound
  float q_lo[6] = {}, q_hi[6] = {};  ///< the bounds: limits less the margin [m, rad]
  /// Joints measured this period [m, rad]; NaN until the first reading, so
  /// that with the term on a step before observe() is refused (a NaN state).
  float q_now[6] = {kNoReading, kNoReading, kNoReading, kNoReading, kNoReading, kNoReading};
  float qdot_map[6][6] = {};  ///< q_dot = qdot_map v_c [m/s, rad/s] near q_now

  /// The bounds: the limits less margin on each side [m, rad], computed in T
  /// and rounded once to float.
  template <class T>
  void set_bounds(const afma6::JointLimits<T>& limits, T margin) {
    for (int j = 0; j < 6; ++j) {
      q_lo[j] = static_cast<float>(limits.q_min(j) + margin);
      q_hi[j] = static_cast<float>(limits.q_max(j) - margin);
    }
  }

  /// The joints q [m, rad] and the twist-to-joint-rate map there, as given.
  void set_joints(const Vec6<float>& q, const Mat6<float>& map) {
    for (int j = 0; j < 6; ++j) {
      q_now[j] = q(j);
      for (int c = 0; c < 6; ++c) qdot_map[j][c] = map(j, c);
    }
  }

  /// The encoders' reading q [m, rad] this period, before the step: the map
  /// pinv(eJe(q)) eVc in double (the Cortex-M7's FPU has double), rounded to
  /// float. kOk and nothing done with the term off. A non-finite q
  /// (kNonFiniteInput) or one more than kSlack beyond the bounds
  /// (kJointOutOfRange: an encoder error) leaves NaN joints, so the next
  /// step is refused (zero velocity) until a good reading comes.
  Status observe(const afma6::Joints<double>& q) {
    if (!enabled) return Status::kOk;
    Status s = q.allFinite() ? Status::kOk : Status::kNonFiniteInput;
    for (int j = 0; j < 6 && s == Status::kOk; ++j)
      if (!(q(j) >= static_cast<double>(q_lo[j]) - kSlack && q(j) <= static_cast<double>(q_hi[j]) + kSlack))
        s = Status::kJointOutOfRange;
    if (s != Status::kOk) {
      set_joints(Vec6<float>::Constant(kNoReading), Mat6<float>::Zero());
      return s;
    }
    set_joints(q.cast<float>(), afma6::qdot_of_camera_twist<double>(q).cast<float>());
    return Status::kOk;
  }

  /// The rollout's start rows: the measured joints, or zeros with the term off.
  template <int kRow0, int D>
  void start(float (&x)[D]) const {
    static_assert(kRow0 + kRows <= D, "JointLimitTerm: six state rows from kRow0");
    for (int j = 0; j < 6; ++j) x[kRow0 + j] = enabled ? q_now[j] : 0.0f;
  }

  /// q += qdot_map v dt on each lane, v [m/s, rad/s], dt [s].
  template <int kRow0, int D, int L>
  void step(float (&x)[D][L], const float (&v)[6][L], float dt) const {
    if (!enabled) return;
    for (int j = 0; j < 6; ++j)
      for (int l = 0; l < L; ++l) {
        float rate = 0.0f;
        for (int c = 0; c < 6; ++c) rate += qdot_map[j][c] * v[c][l];
        x[kRow0 + j][l] += rate * dt;
      }
  }

  /// q[l] += cost on each lane with a joint beyond a bound. A bound that the
  /// reading already lies beyond moves out to the reading for this period:
  /// with a fixed bound, a robot that starts (or is pushed) inside the margin
  /// would have every sample charged on every step until it leaves, a flat
  /// cost with no direction in it; moved to the reading, the term charges
  /// the samples that go deeper and none of those that stay or go back.
  template <int kRow0, int D, int L>
  void add_cost(const float (&x)[D][L], float (&q)[L]) const {
    if (!enabled) return;
    float lo[6], hi[6];
    for (int j = 0; j < 6; ++j) {
      // A NaN reading compares false and keeps the bound (its state is NaN and refused anyway).
      lo[j] = q_now[j] < q_lo[j] ? q_now[j] : q_lo[j];
      hi[j] = q_now[j] > q_hi[j] ? q_now[j] : q_hi[j];
    }
    // Lanes outside, masks instead of ternaries: the form GCC vectorizes
    // (lane_math.hpp); with the joints outside it unrolled the lanes into
    // branches.
    for (int l = 0; l < L; ++l) {
      std::uint32_t beyond = 0u;
      for (int j = 0; j < 6; ++j) {
        const float qj = x[kRow0 + j][l];
        beyond |= lanes::mask(qj < lo[j]) | lanes::mask(qj > hi[j]);
      }
      q[l] += lanes::select(beyond, cost, 0.0f);
    }
  }
};

}  // namespace mppi_vs::mppi
