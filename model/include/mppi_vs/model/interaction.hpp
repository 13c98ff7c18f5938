// Interaction matrices (image Jacobians) of the paper's features, for a
// camera moving with the twist v_c = (v [m/s], w [rad/s]) expressed in the
// camera frame: s_dot = L v_c.
#pragma once

#include <array>
#include <cstdint>

#include "mppi_vs/model/camera.hpp"
#include "mppi_vs/model/pose.hpp"

namespace mppi_vs {

/// How the IBVS interaction matrix L_hat is built (Section II-A).
enum class InteractionCase : std::uint8_t {
  kCurrent = 0,              ///< CASE #0: L(s_t, Z_hat_t), depths propagated
  kCurrentDesiredDepth = 1,  ///< CASE #1: L(s_t, Z*)
  kDesired = 2,              ///< CASE #2: L(s*, Z*), constant
  kMean = 3,                 ///< CASE #3: (CASE #0 + CASE #2) / 2
};

/// 2D point in pixels (Section II-A): d(u, v)/dt for a point at pixel (u, v)
/// with depth Z [m], under the intrinsics cam.
template <class T>
inline Mat<T, 2, 6> interaction_point_pixel(const Vec2<T>& uv, T Z, const CameraIntrinsics<T>& cam) {
  const T ub = uv(0) - cam.u0;  // with respect to the principal point
  const T vb = uv(1) - cam.v0;
  Mat<T, 2, 6> L;
  L << -cam.fu / Z, T(0), ub / Z, ub * vb / cam.fv, -cam.fu - ub * ub / cam.fu, cam.fu / cam.fv * vb,  //
      T(0), -cam.fv / Z, vb / Z, cam.fv + vb * vb / cam.fv, -ub * vb / cam.fu, -cam.fv / cam.fu * ub;
  return L;
}

/// 3D point (eq. 3): dP/dt = -v - w x P for a point P [m] in the camera frame.
template <class T>
inline Mat<T, 3, 6> interaction_point_3d(const Vec3<T>& P) {
  Mat<T, 3, 6> L;
  L << T(-1), T(0), T(0), T(0), -P(2), P(1),  //
      T(0), T(-1), T(0), P(2), T(0), -P(0),   //
      T(0), T(0), T(-1), -P(1), P(0), T(0);
  return L;
}

/// PBVS (Section II-B), s = (c*t_c, theta-u of c*R_c): block-diag(c*R_c, L_thetau).
template <class T>
inline Mat6<T> interaction_pbvs(const Pose<T>& cdMc) {
  Mat6<T> L = Mat6<T>::Zero();
  L.template topLeftCorner<3, 3>() = cdMc.R;
  L.template bottomRightCorner<3, 3>() = interaction_thetau(thetau_from_rotation(cdMc.R));
  return L;
}

/// Stacked IBVS interaction matrix of the four points (8 x 6).
template <class T>
inline Mat<T, 2 * kNumPoints, 6> stacked_interaction_pixel(const std::array<Vec2<T>, kNumPoints>& uv,
                                                           const std::array<T, kNumPoints>& Z,
                                                           const CameraIntrinsics<T>& cam) {
  Mat<T, 2 * kNumPoints, 6> L;
  for (int i = 0; i < kNumPoints; ++i) L.template middleRows<2>(2 * i) = interaction_point_pixel(uv[i], Z[i], cam);
  return L;
}

}  // namespace mppi_vs
