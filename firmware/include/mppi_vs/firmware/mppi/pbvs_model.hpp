// MPPI-PBVS (Section III-B): s = (c*t_c [m], theta-u of c*R_c [rad]),
// s(t+1) = s(t) + L_pbvs(s) v dt, running cost Q |s|^2, with one of the
// paper's visibility treatments:
//   eq. 17: q2 = beta sum_i (exp(-alpha (x_max - |x_i|)) + exp(-alpha (y_max - |y_i|)))
//           on the normalized coordinates of the points predicted from s;
//   eq. 18: the state augmented with the points in the camera frame (R^18),
//           q = w1 |s_pbvs|^2 + w2 |P - P*|^2;
// and optionally the joint-limit term (joint_term.hpp).
// State per lane: t [m] at 0..2, theta-u [rad] at 3..5, then (eq. 18) X_i,
// Y_i, Z_i [m], then the joints q_j [m, rad] from kJoint0 on.
#pragma once

#include "mppi_vs/firmware/mppi/dvs3d_model.hpp"
#include "mppi_vs/model/lane_math.hpp"
#include "mppi_vs/model/pose.hpp"

namespace mppi_vs::mppi {

enum class PbvsVisibility : std::uint8_t { kNone = 0, kEq17 = 1, kEq18 = 2 };

template <PbvsVisibility kVis>
struct PbvsModel {
  static constexpr int kJoint0 = kVis == PbvsVisibility::kEq18 ? 6 + 3 * kNumPoints : 6;  ///< index of q_0
  static constexpr int kStateDim = kJoint0 + JointLimitTerm::kRows;

  float q_weight = 35.0f;                                  ///< Q = q_weight I6 (w1 of eq. 18)
  float beta = 150.0f, alpha = 1e3f;                       ///< eq. 17
  float x_max = 320.0f / 840.0f, y_max = 240.0f / 840.0f;  ///< normalized image half-size
  float w2 = 150.0f;                                       ///< eq. 18
  float p_star[3 * kNumPoints] = {};                       ///< points in the desired camera frame [m]
  Pose<float> cdMo;                                        ///< desired object pose in the camera frame
  JointLimitTerm joints;                                   ///< the joint-limit term, off by default
  /// eq. 18 only: the image term on its points, off by default, on the
  /// intrinsics set_target was given.
  ImageTerm image;

  /// The encoders' joints this period (JointLimitTerm::observe).
  static constexpr bool kHasJointTerm = true;
  static constexpr double kPaperLambda = kPaperLambdaPbvs;  ///< Table I's temperature
  Status observe_joints(const afma6::Joints<double>& q) { return joints.observe(q); }

  void set_target(const VisualTarget<float>& target, const CameraIntrinsics<float>& cam) {
    for (int i = 0; i < kNumPoints; ++i)
      for (int c = 0; c < 3; ++c) p_star[3 * i + c] = target.cP[i](c);
    image.cam = cam;
    x_max = 0.5f * cam.width / cam.fu;
    y_max = 0.5f * cam.height / cam.fv;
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
    joints.start<kJoint0>(x);
  }

  /// The ancillary law (proposals.hpp): C-PBVS, v = -gain c*R_c^T c*t_c,
  /// w = -gain theta-u, rolled out from x0 over T steps of dt [s].
  static constexpr bool kHasAncillary = true;
  AncillaryLaw ancillary;
  template <int T>
  void ancillary_sequence(const float (&x0)[kStateDim], float dt, float (&u)[T][6]) const {
    roll_out_law<PbvsModel, T>(*this, x0, dt, u, [this](const float(&x)[kStateDim][1], float(&v)[6][1]) {
      float R[3][3], err[6];
      lanes::thetau_rotation(x[3][0], x[4][0], x[5][0], R);
      for (int c = 0; c < 3; ++c) {
        err[c] = R[0][c] * x[0][0] + R[1][c] * x[1][0] + R[2][c] * x[2][0];  // (R^T t)_c
        err[3 + c] = x[3 + c][0];
      }
      ancillary.command(err, v);
      return true;
    });
  }

  /// eq. 17 shares the rotation of x between the cost at x and the step out of it.
  static constexpr bool kFusesCostAndStep = kVis == PbvsVisibility::kEq17;

  /// s <- s + L_pbvs(s) v dt [m, rad], v the camera twist [m/s, rad/s], dt [s].
  template <int L>
  MPPI_VS_LANE_INLINE void step(float (&x)[kStateDim][L], const float (&v)[6][L], float dt) const {
    for (int l = 0; l < L; ++l) {
      float R[3][3], L_tu[3][3];
      lanes::thetau_rotation_and_interaction(x[3][l], x[4][l], x[5][l], R, L_tu);
      advance(x, l, R, L_tu, v, dt);
    }
    if constexpr (kVis == PbvsVisibility::kEq18) step_points(x, v, dt);
    joints.step<kJoint0>(x, v, dt);
  }

  /// The running cost q(s) of each lane.
  template <int L>
  MPPI_VS_LANE_INLINE void cost(const float (&x)[kStateDim][L], float (&q)[L]) const {
    for (int l = 0; l < L; ++l) q[l] = quadratic(x, l);
    if constexpr (kVis == PbvsVisibility::kEq17)
      for (int l = 0; l < L; ++l) {
        float R[3][3];
        lanes::thetau_rotation(x[3][l], x[4][l], x[5][l], R);
        q[l] += beta * barrier(R, x[0][l], x[1][l], x[2][l]);
      }
    if constexpr (kVis == PbvsVisibility::kEq18) {
      const float* rows[3 * kNumPoints];
      for (int r = 0; r < 3 * kNumPoints; ++r) rows[r] = x[6 + r];
      float sq[L];
      points_squared_error<L>(rows, p_star, sq);
      for (int l = 0; l < L; ++l) q[l] += w2 * sq[l];
      image.add_cost<L>(rows, q);
    }
    joints.add_cost<kJoint0>(x, q);
  }

  /// cost(x, q) then step(x, v, dt), the same bits, with one rotation per lane (eq. 17).
  template <int L>
  MPPI_VS_LANE_INLINE void cost_then_step(float (&x)[kStateDim][L], float (&q)[L], const float (&v)[6][L],
                                          float dt) const {
    static_assert(kVis == PbvsVisibility::kEq17, "cost_then_step: eq. 17 only");
    for (int l = 0; l < L; ++l) {
      float R[3][3], L_tu[3][3];
      lanes::thetau_rotation_and_interaction(x[3][l], x[4][l], x[5][l], R, L_tu);
      q[l] = quadratic(x, l) + beta * barrier(R, x[0][l], x[1][l], x[2][l]);
      advance(x, l, R, L_tu, v, dt);
    }
    // The joints' cost at x before their step, as cost() then step() do.
    joints.add_cost<kJoint0>(x, q);
    joints.step<kJoint0>(x, v, dt);
  }

 private:
  // The helpers are forced inline on SIMD targets: a call left in a lane loop keeps it scalar.
  // Lane l of c*t_c' = c*R_c v, (theta u)' = L_thetau w, with R and L_thetau from
  // lane_math.hpp (the same bits as rotation_from_thetau and interaction_thetau).
  template <int L>
  MPPI_VS_LANE_INLINE static void advance(float (&x)[kStateDim][L], int l, const float (&R)[3][3],
                                          const float (&L_tu)[3][3], const float (&v)[6][L], float dt) {
    for (int c = 0; c < 3; ++c) {
      x[c][l] += lanes::dot3(R[c], v[0][l], v[1][l], v[2][l]) * dt;
      x[3 + c][l] += lanes::dot3(L_tu[c], v[3][l], v[4][l], v[5][l]) * dt;
    }
  }

  template <int L>
  static void step_points(float (&x)[kStateDim][L], const float (&v)[6][L], float dt) {
    float* rows[3 * kNumPoints];
    for (int r = 0; r < 3 * kNumPoints; ++r) rows[r] = x[6 + r];
    step_points_3d<L>(rows, v, dt);
  }

  template <int L>
  MPPI_VS_LANE_INLINE float quadratic(const float (&x)[kStateDim][L], int l) const {
    float sq = 0.0f;
    for (int r = 0; r < 6; ++r) sq += x[r][l] * x[r][l];
    return q_weight * sq;
  }

  // The exponential barrier of eq. 17 for the camera at c*t_c = (tx, ty, tz) [m]
  // with c*R_c = R; a point behind the camera costs as much as the largest
  // barrier value (the exponent is capped at 80 to stay finite).
  MPPI_VS_LANE_INLINE float barrier(const float (&R)[3][3], float tx, float ty, float tz) const {
    // R^T's rows are R's columns.
    const float R_col0[3] = {R[0][0], R[1][0], R[2][0]}, R_col1[3] = {R[0][1], R[1][1], R[2][1]},
                R_col2[3] = {R[0][2], R[1][2], R[2][2]};
    float sum = 0.0f;
#pragma GCC unroll 4  // straight-line lane body: the loop over lanes is the one to vectorize
    for (int i = 0; i < kNumPoints; ++i) {
      // cP = c*R_c^T (c*P - c*t_c): cMc* = (c*Mc)^-1.
      const float d0 = p_star[3 * i] - tx, d1 = p_star[3 * i + 1] - ty, d2 = p_star[3 * i + 2] - tz;
      const float X = lanes::dot3(R_col0, d0, d1, d2), Y = lanes::dot3(R_col1, d0, d1, d2),
                  Z = lanes::dot3(R_col2, d0, d1, d2);
      const std::uint32_t behind = lanes::mask(!(Z > 0.0f));
      const float ax = lanes::select(behind, 1e3f, lanes::abs(X / Z));
      const float ay = lanes::select(behind, 1e3f, lanes::abs(Y / Z));
      const float ex = alpha * (ax - x_max), ey = alpha * (ay - y_max);
      sum += lanes::exp(lanes::select(lanes::mask(ex < 80.0f), ex, 80.0f)) +
             lanes::exp(lanes::select(lanes::mask(ey < 80.0f), ey, 80.0f));
    }
    return sum;
  }
};

}  // namespace mppi_vs::mppi
