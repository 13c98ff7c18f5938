// MPPI-3DVS (Section III-B): the four points in the camera frame [m],
// P(t+1) = P(t) + L_3d(P) v dt (eq. 3), running cost Q |P - P*|^2, and
// optionally the joint-limit term (joint_term.hpp).
// State per lane: X_i, Y_i, Z_i [m] at 3i, 3i+1, 3i+2, the joints q_j [m, rad]
// at 12 + j.
#pragma once

#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/firmware/mppi/joint_term.hpp"
#include "mppi_vs/firmware/mppi/params.hpp"
#include "mppi_vs/firmware/mppi/proposals.hpp"
#include "mppi_vs/model/pinv.hpp"

namespace mppi_vs::mppi {

/// dP/dt = -v - w x P for every point, on a block of lanes, in place.
template <int L>
inline void step_points_3d(float* const* P, const float (&v)[6][L], float dt) {
  for (int i = 0; i < kNumPoints; ++i) {
    float* X = P[3 * i];
    float* Y = P[3 * i + 1];
    float* Z = P[3 * i + 2];
    for (int l = 0; l < L; ++l) {
      const float x = X[l], y = Y[l], z = Z[l];
      X[l] = x + (-v[0][l] - v[4][l] * z + v[5][l] * y) * dt;
      Y[l] = y + (-v[1][l] - v[5][l] * x + v[3][l] * z) * dt;
      Z[l] = z + (-v[2][l] - v[3][l] * y + v[4][l] * x) * dt;
    }
  }
}

/// sum_i |P_i - P*_i|^2 on a block of lanes.
template <int L>
inline void points_squared_error(const float* const* P, const float (&p_star)[3 * kNumPoints], float (&sq)[L]) {
  for (int l = 0; l < L; ++l) sq[l] = 0.0f;
  for (int r = 0; r < 3 * kNumPoints; ++r)
    for (int l = 0; l < L; ++l) {
      const float e = P[r][l] - p_star[r];
      sq[l] += e * e;
    }
}

/// The image term on points in the camera frame (not in the paper's 3DVS or
/// PBVS costs; IbvsModel's C1 on predicted 3D points): with it enabled, a lane
/// with a point behind the camera (Z <= 0) or projected outside the w x h
/// image of cam costs `cost` more.
struct ImageTerm {
  bool enabled = false;
  float cost = 1e7f;
  CameraIntrinsics<float> cam;  ///< the controller's intrinsics

  /// q[l] += cost on each lane out of view; P: the 3 kNumPoints rows X_i, Y_i,
  /// Z_i [m]. Tested without a divide: for Z > 0, 0 <= u0 + fu X / Z <= w iff
  /// -u0 Z <= fu X <= (w - u0) Z, the same for v.
  template <int L>
  void add_cost(const float* const* P, float (&q)[L]) const {
    if (!enabled) return;
    alignas(64) float out[L] = {};  // 0/1 flags as floats: no branch in the lane loops
    const float u_lo = -cam.u0, u_hi = cam.width - cam.u0, v_lo = -cam.v0, v_hi = cam.height - cam.v0;
    for (int i = 0; i < kNumPoints; ++i) {
      const float* X = P[3 * i];
      const float* Y = P[3 * i + 1];
      const float* Z = P[3 * i + 2];
      for (int l = 0; l < L; ++l) {
        const float fx = cam.fu * X[l], fy = cam.fv * Y[l], z = Z[l];
        const bool inside = (z > 0.0f) & (fx >= u_lo * z) & (fx <= u_hi * z) & (fy >= v_lo * z) & (fy <= v_hi * z);
        out[l] = inside ? out[l] : 1.0f;
      }
    }
    for (int l = 0; l < L; ++l) q[l] += out[l] > 0.0f ? cost : 0.0f;
  }
};

struct Dvs3dModel {
  static constexpr int kPointRows = 3 * kNumPoints;
  static constexpr int kJoint0 = kPointRows;  ///< index of q_0 in the state
  static constexpr int kStateDim = kJoint0 + JointLimitTerm::kRows;

  float q_weight = 35.0f;  ///< Q = q_weight I12, a pure number: q1 and lambda are in m^2
  float p_star[3 * kNumPoints] = {};
  JointLimitTerm joints;  ///< the joint-limit term, off by default
  ImageTerm image;        ///< the image term, off by default

  /// The encoders' joints this period (JointLimitTerm::observe).
  static constexpr bool kHasJointTerm = true;
  static constexpr double kPaperLambda = kPaperLambda3dvs;  ///< Table I's temperature [m^2]
  Status observe_joints(const afma6::Joints<double>& q) { return joints.observe(q); }

  void set_target(const VisualTarget<float>& target) {
    for (int i = 0; i < kNumPoints; ++i)
      for (int c = 0; c < 3; ++c) p_star[3 * i + c] = target.cP[i](c);
  }

  void make_state(const FeatureFrame<float>& f, const std::array<float, kNumPoints>&, float (&x)[kStateDim]) const {
    for (int i = 0; i < kNumPoints; ++i)
      for (int c = 0; c < 3; ++c) x[3 * i + c] = f.cP[i](c);
    joints.start<kJoint0>(x);
  }

  /// The ancillary law (proposals.hpp): C-3DVS, v = -gain pinv(L_3d) (P - P*),
  /// rolled out from x0 over T steps of dt [s].
  static constexpr bool kHasAncillary = true;
  AncillaryLaw ancillary;
  template <int T>
  void ancillary_sequence(const float (&x0)[kStateDim], float dt, float (&u)[T][6]) const {
    roll_out_law<Dvs3dModel, T>(*this, x0, dt, u, [this](const float(&x)[kStateDim][1], float(&v)[6][1]) {
      double L[kPointRows][6], e[kPointRows], sol[6];  // in double, as IbvsModel's
      for (int i = 0; i < kNumPoints; ++i) {           // dP/dt = -v - w x P (step_points_3d)
        const float X = x[3 * i][0], Y = x[3 * i + 1][0], Z = x[3 * i + 2][0];
        const float rows[3][6] = {
            {-1.0f, 0.0f, 0.0f, 0.0f, -Z, Y}, {0.0f, -1.0f, 0.0f, Z, 0.0f, -X}, {0.0f, 0.0f, -1.0f, -Y, X, 0.0f}};
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 6; ++c) L[3 * i + r][c] = static_cast<double>(rows[r][c]);
          e[3 * i + r] = static_cast<double>(x[3 * i + r][0] - p_star[3 * i + r]);
        }
      }
      if (!least_squares_normal(L, e, sol)) return false;
      float step[6];
      for (int c = 0; c < 6; ++c) step[c] = static_cast<float>(sol[c]);
      ancillary.command(step, v);
      return true;
    });
  }

  template <int L>
  void step(float (&x)[kStateDim][L], const float (&v)[6][L], float dt) const {
    float* rows[kPointRows];
    for (int r = 0; r < kPointRows; ++r) rows[r] = x[r];
    step_points_3d<L>(rows, v, dt);
    joints.step<kJoint0>(x, v, dt);
  }

  template <int L>
  void cost(const float (&x)[kStateDim][L], float (&q)[L]) const {
    const float* rows[kPointRows];
    for (int r = 0; r < kPointRows; ++r) rows[r] = x[r];
    points_squared_error<L>(rows, p_star, q);
    for (int l = 0; l < L; ++l) q[l] *= q_weight;
    image.add_cost<L>(rows, q);
    joints.add_cost<kJoint0>(x, q);
  }
};

}  // namespace mppi_vs::mppi
