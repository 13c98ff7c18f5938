// MPPI-IBVS (Section III-B): the rollout model s(t+1) = s(t) + L_hat v dt on
// the four image points in pixels, with the depths Z_i predicted by the 3D
// point model (eq. 3), and the running cost q = q1 + q2:
//   q1 = Q |s - s*|^2 [px^2], q2 = 1e7 C1 (a point outside the image or
//   behind the camera) + 1e5 C2 (a depth beyond Z_max),
// and optionally the joint-limit term (joint_term.hpp).
// State per lane: u_i, v_i [px] at 2i, 2i+1, Z_i [m] at 8 + i, the joints
// q_j [m, rad] at 12 + j.
#pragma once

#include <cstdint>
#include <limits>

#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/firmware/mppi/joint_term.hpp"
#include "mppi_vs/firmware/mppi/params.hpp"
#include "mppi_vs/firmware/mppi/proposals.hpp"
#include "mppi_vs/model/afma6.hpp"
#include "mppi_vs/model/interaction.hpp"
#include "mppi_vs/model/lane_math.hpp"
#include "mppi_vs/model/pinv.hpp"

namespace mppi_vs::mppi {

struct IbvsModel {
  static constexpr int kJoint0 = 3 * kNumPoints;  ///< index of q_0 in the state
  static constexpr int kStateDim = kJoint0 + JointLimitTerm::kRows;

  InteractionCase l_case = InteractionCase::kCurrent;
  float q_weight = 2.5f;   ///< Q = q_weight I8, a pure number: q1 and lambda are in px^2
  bool visibility = true;  ///< the 1e7 C1 term
  float visibility_cost = 1e7f;
  float z_max = std::numeric_limits<float>::infinity();  ///< C2 bound on every depth [m]
  float z_max_cost = 1e5f;
  CameraIntrinsics<float> cam_hat;       ///< the controller's estimate of the intrinsics
  float s_star[2 * kNumPoints] = {};     ///< desired pixels
  float z_star[kNumPoints] = {};         ///< desired depths [m]
  float l_star[2 * kNumPoints][6] = {};  ///< L(s*, Z*) for CASE #2 and #3
  JointLimitTerm joints;                 ///< the joint-limit term, off by default
  /// The ancillary law of the proposal groups (proposals.hpp): C-IBVS with
  /// this model's L_hat case, v = -gain pinv(L_hat) (s - s*).
  static constexpr bool kHasAncillary = true;
  AncillaryLaw ancillary;

  /// The encoders' joints this period (JointLimitTerm::observe).
  static constexpr bool kHasJointTerm = true;
  static constexpr double kPaperLambda = kPaperLambdaIbvs;  ///< Table I's temperature [px^2]
  Status observe_joints(const afma6::Joints<double>& q) { return joints.observe(q); }

  /// Takes s* [px], Z* [m] from the target and the controller's intrinsics
  /// cam [px], and precomputes the constant L(s*, Z*), which needs both.
  void set_target(const VisualTarget<float>& target, const CameraIntrinsics<float>& cam) {
    cam_hat = cam;
    std::array<float, kNumPoints> Z;
    for (int i = 0; i < kNumPoints; ++i) {
      s_star[2 * i] = target.uv[i](0);
      s_star[2 * i + 1] = target.uv[i](1);
      z_star[i] = Z[i] = target.cP[i](2);
    }
    const Mat<float, 2 * kNumPoints, 6> L = stacked_interaction_pixel(target.uv, Z, cam_hat);
    for (int r = 0; r < 2 * kNumPoints; ++r)
      for (int c = 0; c < 6; ++c) l_star[r][c] = L(r, c);
  }

  /// The rollout's start state: measured pixels and estimated depths.
  static constexpr bool kUsesDepthEstimate = true;
  void make_state(const FeatureFrame<float>& f, const std::array<float, kNumPoints>& Z, float (&x)[kStateDim]) const {
    for (int i = 0; i < kNumPoints; ++i) {
      x[2 * i] = f.uv[i](0);
      x[2 * i + 1] = f.uv[i](1);
      x[2 * kNumPoints + i] = Z[i];
    }
    joints.start<kJoint0>(x);
  }

  /// The C-IBVS law rolled out in this model from x0 over T steps of dt [s]:
  /// u[t] is the twist [m/s, rad/s] the law commands at the predicted x_t.
  /// Where L_hat loses rank the rest of the sequence is zero.
  template <int T>
  void ancillary_sequence(const float (&x0)[kStateDim], float dt, float (&u)[T][6]) const {
    roll_out_law<IbvsModel, T>(
        *this, x0, dt, u, [this](const float(&x)[kStateDim][1], float(&v)[6][1]) { return classical_twist(x, v); });
  }

  template <int L>
  void step(float (&x)[kStateDim][L], const float (&v)[6][L], float dt) const {
    // One kernel per case, chosen once per call: no branch in the lane loops.
    switch (l_case) {
      case InteractionCase::kCurrent: step_case<InteractionCase::kCurrent, L>(x, v, dt); break;
      case InteractionCase::kCurrentDesiredDepth: step_case<InteractionCase::kCurrentDesiredDepth, L>(x, v, dt); break;
      case InteractionCase::kDesired: step_case<InteractionCase::kDesired, L>(x, v, dt); break;
      case InteractionCase::kMean: step_case<InteractionCase::kMean, L>(x, v, dt); break;
    }  // every case, no default: a new one is a -Wswitch error until handled
    joints.step<kJoint0>(x, v, dt);
  }

  template <int L>
  void cost(const float (&x)[kStateDim][L], float (&q)[L]) const {
    const float w = cam_hat.width, h = cam_hat.height, z_bound = z_max, c2 = z_max_cost, qw = q_weight;
    const float c1 = visibility ? visibility_cost : 0.0f;
    float su[kNumPoints], sv[kNumPoints];
    for (int i = 0; i < kNumPoints; ++i) {
      su[i] = s_star[2 * i];
      sv[i] = s_star[2 * i + 1];
    }
    // Lanes outside, masks instead of ternaries: the form GCC vectorizes
    // (lane_math.hpp); with the points outside it unrolled the lanes into
    // branches.
    for (int l = 0; l < L; ++l) {
      float sq = 0.0f;
      std::uint32_t out = 0u, deep = 0u;
      for (int i = 0; i < kNumPoints; ++i) {
        const float u = x[2 * i][l], v = x[2 * i + 1][l], Z = x[2 * kNumPoints + i][l];
        const float eu = u - su[i], ev = v - sv[i];
        sq += eu * eu + ev * ev;
        using lanes::mask;
        out |= ~(mask(u >= 0.0f) & mask(u <= w) & mask(v >= 0.0f) & mask(v <= h) & mask(Z > 0.0f));
        deep |= mask(Z > z_bound);
      }
      q[l] = qw * sq + lanes::select(out, c1, 0.0f) + lanes::select(deep, c2, 0.0f);
    }
    joints.add_cost<kJoint0>(x, q);
  }

 private:
  // The C-IBVS twist at state x (lane 0), with the interaction rows of
  // step_case; false (v zero) if L_hat is singular.
  bool classical_twist(const float (&x)[kStateDim][1], float (&v)[6][1]) const {
    // The normal equations in double: they square L_hat's condition number
    // (the t_x / w_y ambiguity of four coplanar points makes it ~100).
    double L[2 * kNumPoints][6], e[2 * kNumPoints], sol[6];
    const float fu = cam_hat.fu, fv = cam_hat.fv, u0 = cam_hat.u0, v0 = cam_hat.v0;
    const bool current = l_case != InteractionCase::kDesired, desired = !current || l_case == InteractionCase::kMean;
    const float w_cur = l_case == InteractionCase::kMean ? 0.5f : 1.0f, w_des = w_cur;
    for (int i = 0; i < kNumPoints; ++i) {
      const float ub = x[2 * i][0] - u0, vb = x[2 * i + 1][0] - v0;
      const float Z = l_case == InteractionCase::kCurrentDesiredDepth ? z_star[i] : x[2 * kNumPoints + i][0];
      const float iz = 1.0f / Z;
      const float lu[6] = {-fu * iz, 0.0f, ub * iz, ub * vb / fv, -(fu + ub * ub / fu), fu / fv * vb};
      const float lv[6] = {0.0f, -fv * iz, vb * iz, fv + vb * vb / fv, -ub * vb / fu, -fv / fu * ub};
      for (int c = 0; c < 6; ++c) {
        L[2 * i][c] =
            static_cast<double>((current ? w_cur * lu[c] : 0.0f) + (desired ? w_des * l_star[2 * i][c] : 0.0f));
        L[2 * i + 1][c] =
            static_cast<double>((current ? w_cur * lv[c] : 0.0f) + (desired ? w_des * l_star[2 * i + 1][c] : 0.0f));
      }
      e[2 * i] = static_cast<double>(x[2 * i][0] - s_star[2 * i]);
      e[2 * i + 1] = static_cast<double>(x[2 * i + 1][0] - s_star[2 * i + 1]);
    }
    if (!least_squares_normal(L, e, sol)) return false;
    float step[6];
    for (int c = 0; c < 6; ++c) step[c] = static_cast<float>(sol[c]);
    ancillary.command(step, v);
    return true;
  }

  template <InteractionCase kCase, int L>
  void step_case(float (&x)[kStateDim][L], const float (&v)[6][L], float dt) const {
    constexpr bool kUseCurrent = kCase != InteractionCase::kDesired;
    constexpr bool kUseDesired = kCase == InteractionCase::kDesired || kCase == InteractionCase::kMean;
    constexpr bool kEstimatedDepth = kCase == InteractionCase::kCurrent || kCase == InteractionCase::kMean;
    constexpr bool kMean = kCase == InteractionCase::kMean;
    const float fu = cam_hat.fu, fv = cam_hat.fv, u0 = cam_hat.u0, v0 = cam_hat.v0;
    const float fu_over_fv = fu / fv, fv_over_fu = fv / fu, inv_fu = 1.0f / fu, inv_fv = 1.0f / fv;
    for (int i = 0; i < kNumPoints; ++i) {
      float* xu = x[2 * i];
      float* xv = x[2 * i + 1];
      float* xz = x[2 * kNumPoints + i];
      // Copies of the L(s*) rows: read through pointers, the compiler could not rule out that
      // the state writes alias them, and left the kDesired and kMean kernels scalar
      // (bench/RESULTS.md).
      float lu[6], lv[6];
      for (int c = 0; c < 6; ++c) {
        lu[c] = l_star[2 * i][c];
        lv[c] = l_star[2 * i + 1][c];
      }
      const float z_des = z_star[i];
      for (int l = 0; l < L; ++l) {
        const float vx = v[0][l], vy = v[1][l], vz = v[2][l], wx = v[3][l], wy = v[4][l], wz = v[5][l];
        const float ub = xu[l] - u0, vb = xv[l] - v0, Z = xz[l];
        float du = 0.0f, dv = 0.0f;
        if constexpr (kUseCurrent) {
          const float inv_z = 1.0f / (kEstimatedDepth ? Z : z_des);
          du = -fu * inv_z * vx + ub * inv_z * vz + ub * vb * inv_fv * wx - (fu + ub * ub * inv_fu) * wy +
               fu_over_fv * vb * wz;
          dv = -fv * inv_z * vy + vb * inv_z * vz + (fv + vb * vb * inv_fv) * wx - ub * vb * inv_fu * wy -
               fv_over_fu * ub * wz;
          if constexpr (kMean) {
            du *= 0.5f;
            dv *= 0.5f;
          }
        }
        if constexpr (kUseDesired) {
          const float w_des = kMean ? 0.5f : 1.0f;
          du += w_des * (lu[0] * vx + lu[1] * vy + lu[2] * vz + lu[3] * wx + lu[4] * wy + lu[5] * wz);
          dv += w_des * (lv[0] * vx + lv[1] * vy + lv[2] * vz + lv[3] * wx + lv[4] * wy + lv[5] * wz);
        }
        // Depth by the 3D point model, X = x Z, Y = y Z from the predicted pixels.
        const float X = ub * inv_fu * Z, Y = vb * inv_fv * Z;
        const float dz = -vz - wx * Y + wy * X;
        xu[l] += du * dt;
        xv[l] += dv * dt;
        xz[l] += dz * dt;
      }
    }
  }
};

/// The MPPI-IBVS model of one task: the target (s*, Z*), the controller's
/// intrinsics cam_hat [px] and the L_hat case; every other member at its
/// default (no Z_max bound, no joint-limit term, the ancillary law's gain).
inline IbvsModel make_ibvs_model(const VisualTarget<float>& target, const CameraIntrinsics<float>& cam_hat,
                                 InteractionCase l_case = InteractionCase::kCurrent) {
  IbvsModel m;
  m.l_case = l_case;
  m.set_target(target, cam_hat);
  return m;
}

}  // namespace mppi_vs::mppi
