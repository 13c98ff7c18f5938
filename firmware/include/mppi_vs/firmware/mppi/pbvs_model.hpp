// MPPI-PBVS (Section III-B): s = (c*t_c [m], theta-u of c*R_c [rad]),
// s(t+1) = s(t) + L_pbvs(s) v dt, running cost Q |s|^2, with one of the
// paper's visibility treatments:
//   eq. 17: q2 = beta sum_i (exp(-alpha (x_max - |x_i|)) + exp(-alpha (y_max - |y_i|)))
//           on the normalized coordinates of the points predicted from s;
//   eq. 18: the state augmented with the points in the camera frame (R^18),
//           q = w1 |s_pbvs|^2 + w2 |P - P*|^2.
// State per lane: t at 0..2, theta-u at 3..5, then (eq. 18) X_i, Y_i, Z_i.
#pragma once

#include "mppi_vs/firmware/mppi/dvs3d_model.hpp"
#include "mppi_vs/model/lane_math.hpp"
#include "mppi_vs/model/pose.hpp"

namespace mppi_vs::mppi {

enum class PbvsVisibility : std::uint8_t { kNone = 0, kEq17 = 1, kEq18 = 2 };

template <PbvsVisibility kVis>
struct PbvsModel {
  static constexpr int kStateDim = kVis == PbvsVisibility::kEq18 ? 6 + 3 * kNumPoints : 6;

  float q_weight = 35.0f;                                  ///< Q = q_weight I6 (w1 of eq. 18)
  float beta = 150.0f, alpha = 1e3f;                       ///< eq. 17
  float x_max = 320.0f / 840.0f, y_max = 240.0f / 840.0f;  ///< normalized image half-size
  float w2 = 150.0f;                                       ///< eq. 18
  float p_star[3 * kNumPoints] = {};                       ///< points in the desired camera frame [m]
  Pose<float> cdMo;                                        ///< desired object pose in the camera frame

  void set_target(const VisualTarget<float>& target, const CameraIntrinsics<float>& cam_hat) {
    for (int i = 0; i < kNumPoints; ++i)
      for (int c = 0; c < 3; ++c) p_star[3 * i + c] = target.cP[i](c);
    x_max = 0.5f * cam_hat.width / cam_hat.fu;
    y_max = 0.5f * cam_hat.height / cam_hat.fv;
    cdMo = target.cdMo;
  }

  void make_state(const FeatureFrame<float>& f, const std::array<float, kNumPoints>&, float (&x)[kStateDim]) const {
    const Pose<float> cdMc = cdMo * f.cMo.inverse();
    const Vec3<float> tu = thetau_from_rotation(cdMc.R);
    for (int c = 0; c < 3; ++c) {
      x[c] = cdMc.t(c);
      x[3 + c] = tu(c);
    }
    if constexpr (kVis == PbvsVisibility::kEq18)
      for (int i = 0; i < kNumPoints; ++i)
        for (int c = 0; c < 3; ++c) x[6 + 3 * i + c] = f.cP[i](c);
  }

  template <int L>
  void step(float (&x)[kStateDim][L], const float (&v)[6][L], float dt) const {
    // c*t_c' = c*R_c v, (theta u)' = L_thetau w, branch-free per lane (lane_math.hpp:
    // the same bits as rotation_from_thetau and interaction_thetau, in SIMD registers).
    for (int l = 0; l < L; ++l) {
      float R[3][3], L_tu[3][3];
      lanes::thetau_rotation_and_interaction(x[3][l], x[4][l], x[5][l], R, L_tu);
      for (int c = 0; c < 3; ++c) {
        x[c][l] += lanes::dot3(R[c], v[0][l], v[1][l], v[2][l]) * dt;
        x[3 + c][l] += lanes::dot3(L_tu[c], v[3][l], v[4][l], v[5][l]) * dt;
      }
    }
    if constexpr (kVis == PbvsVisibility::kEq18) {
      float* rows[3 * kNumPoints];
      for (int r = 0; r < 3 * kNumPoints; ++r) rows[r] = x[6 + r];
      step_points_3d<L>(rows, v, dt);
    }
  }

  template <int L>
  void cost(const float (&x)[kStateDim][L], float (&q)[L]) const {
    for (int l = 0; l < L; ++l) {
      float sq = 0.0f;
      for (int r = 0; r < 6; ++r) sq += x[r][l] * x[r][l];
      q[l] = q_weight * sq;
    }
    if constexpr (kVis == PbvsVisibility::kEq17) add_eq17(x, q);
    if constexpr (kVis == PbvsVisibility::kEq18) {
      const float* rows[3 * kNumPoints];
      for (int r = 0; r < 3 * kNumPoints; ++r) rows[r] = x[6 + r];
      float sq[L];
      points_squared_error<L>(rows, p_star, sq);
      for (int l = 0; l < L; ++l) q[l] += w2 * sq[l];
    }
  }

 private:
  // Exponential barrier of eq. 17; a point behind the camera costs as much as
  // the largest barrier value (the exponent is capped at 80 to stay finite).
  // Branch-free per lane (lane_math.hpp), the same bits as with Eigen and dmath.
  template <int L>
  void add_eq17(const float (&x)[kStateDim][L], float (&q)[L]) const {
    for (int l = 0; l < L; ++l) {
      float R[3][3], L_unused[3][3];  // the interaction rows are dead code here, dropped by the compiler
      lanes::thetau_rotation_and_interaction(x[3][l], x[4][l], x[5][l], R, L_unused);
      // R^T's rows are R's columns.
      const float R_col0[3] = {R[0][0], R[1][0], R[2][0]}, R_col1[3] = {R[0][1], R[1][1], R[2][1]},
                  R_col2[3] = {R[0][2], R[1][2], R[2][2]};
      float barrier = 0.0f;
#pragma GCC unroll 4  // straight-line lane body: the loop over lanes is the one to vectorize
      for (int i = 0; i < kNumPoints; ++i) {
        // cP = c*R_c^T (c*P - c*t_c): cMc* = (c*Mc)^-1.
        const float d0 = p_star[3 * i] - x[0][l], d1 = p_star[3 * i + 1] - x[1][l], d2 = p_star[3 * i + 2] - x[2][l];
        const float X = lanes::dot3(R_col0, d0, d1, d2), Y = lanes::dot3(R_col1, d0, d1, d2),
                    Z = lanes::dot3(R_col2, d0, d1, d2);
        const std::uint32_t behind = lanes::mask(!(Z > 0.0f));
        const float ax = lanes::select(behind, 1e3f, lanes::abs(X / Z));
        const float ay = lanes::select(behind, 1e3f, lanes::abs(Y / Z));
        const float ex = alpha * (ax - x_max), ey = alpha * (ay - y_max);
        barrier += lanes::exp(lanes::select(lanes::mask(ex < 80.0f), ex, 80.0f)) +
                   lanes::exp(lanes::select(lanes::mask(ey < 80.0f), ey, 80.0f));
      }
      q[l] += beta * barrier;
    }
  }
};

}  // namespace mppi_vs::mppi
