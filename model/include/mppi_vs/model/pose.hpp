// Rigid transforms in SE(3) and the theta-u rotation parameterization.
//
// Notation as in ViSP: aMb maps coordinates in frame b to frame a,
// p_a = aRb p_b + atb. Translations in metres, angles in radians.
#pragma once

#include "mppi_vs/model/math.hpp"
#include "mppi_vs/model/types.hpp"

namespace mppi_vs {

template <class T>
struct Pose {
  Mat3<T> R = Mat3<T>::Identity();
  Vec3<T> t = Vec3<T>::Zero();

  static Pose identity() { return Pose{}; }
  /// aMb * bMc = aMc.
  Pose operator*(const Pose& o) const { return Pose{R * o.R, R * o.t + t}; }
  /// bMa from aMb.
  Pose inverse() const {
    const Mat3<T> Rt = R.transpose();
    return Pose{Rt, -(Rt * t)};
  }
  /// p_a from p_b.
  Vec3<T> apply(const Vec3<T>& p) const { return R * p + t; }
  template <class U>
  Pose<U> cast() const {
    return Pose<U>{R.template cast<U>(), t.template cast<U>()};
  }
};

namespace detail {
// sin(x)/x, (1 - cos x)/x^2 with series below a threshold where the direct
// formula loses precision.
template <class T>
inline T small_angle() {
  return std::is_same_v<T, double> ? T(1e-4) : T(2e-2);
}
// The series and the direct forms are functions of their own so that the
// branch-free lane versions (lane_math.hpp) compute exactly the same operations.
template <class T>
inline T sinc_series(T x) {
  return T(1) - x * x / T(6) + x * x * x * x / T(120);
}
template <class T>
inline T one_minus_cos_over_sq_series(T x) {
  return T(0.5) - x * x / T(24) + x * x * x * x / T(720);
}
template <class T>
inline T sinc(T x) {
  if (dmath::abs(x) < small_angle<T>()) return sinc_series(x);
  return dmath::sin(x) / x;
}
template <class T>
inline T one_minus_cos_over_sq(T x) {
  if (dmath::abs(x) < small_angle<T>()) return one_minus_cos_over_sq_series(x);
  return (T(1) - dmath::cos(x)) / (x * x);
}
// k = (1 - sinc(theta) / sinc^2(theta/2)) / theta^2 of L_thetau, -> 1/12 + theta^2/720 near 0.
template <class T>
inline T thetau_k_threshold() {
  return T(4) * small_angle<T>();
}
template <class T>
inline T thetau_k_series(T theta) {
  return T(1) / T(12) + theta * theta / T(720);
}
template <class T>
inline T thetau_k_direct(T theta, T sinc_theta, T sinc_half_theta) {
  return (T(1) - sinc_theta / (sinc_half_theta * sinc_half_theta)) / (theta * theta);
}
}  // namespace detail

/// Rotation matrix of the rotation vector theta-u [rad] (Rodrigues).
template <class T>
inline Mat3<T> rotation_from_thetau(const Vec3<T>& tu) {
  const T theta = dmath::sqrt(tu.squaredNorm());
  const Mat3<T> S = skew(tu);
  return Mat3<T>::Identity() + detail::sinc(theta) * S + detail::one_minus_cos_over_sq(theta) * (S * S);
}

/// theta-u of a rotation matrix, theta in [0, pi]. Robust near 0 and near pi.
template <class T>
inline Vec3<T> thetau_from_rotation(const Mat3<T>& R) {
  const Vec3<T> w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin(theta) u
  const T s = T(0.5) * dmath::sqrt(w.squaredNorm());
  const T c = T(0.5) * (R.trace() - T(1));
  const T theta = dmath::atan2(s, c);
  if (c > T(0)) {
    // theta < pi/2: u theta = w theta / (2 s), with theta/s -> 1 as s -> 0.
    const T ratio = s > std::numeric_limits<T>::min() ? theta / s : T(1);
    return T(0.5) * ratio * w;
  }
  // theta >= pi/2: the axis from the symmetric part, u u^T = (R + R^T - 2c I) / (2 (1 - c)).
  const Mat3<T> Sym = (R + R.transpose()) * T(0.5) - c * Mat3<T>::Identity();
  int k = 0;
  if (Sym(1, 1) > Sym(k, k)) k = 1;
  if (Sym(2, 2) > Sym(k, k)) k = 2;
  Vec3<T> u = Sym.col(k);
  u /= dmath::sqrt(u.squaredNorm());
  if (u.dot(w) < T(0)) u = -u;  // sign from the antisymmetric part
  return theta * u;
}

/// Pose from a translation [m] and theta-u [rad].
template <class T>
inline Pose<T> pose_from_translation_thetau(const Vec3<T>& t, const Vec3<T>& tu) {
  return Pose<T>{rotation_from_thetau(tu), t};
}

/// Exact SE(3) exponential: the displacement after moving for dt [s] with the
/// constant twist (v [m/s], w [rad/s]) expressed in the moving frame. For a
/// camera at oMc, the new pose is oMc * se3_exp(v, dt).
template <class T>
inline Pose<T> se3_exp(const Vec6<T>& twist, T dt) {
  const Vec3<T> v = twist.template head<3>() * dt;
  const Vec3<T> w = twist.template tail<3>() * dt;
  const T theta = dmath::sqrt(w.squaredNorm());
  const Mat3<T> S = skew(w);
  // V = I + (1 - cos)/theta^2 S + (theta - sin)/theta^3 S^2
  T c3;
  if (theta < detail::small_angle<T>()) {
    c3 = T(1) / T(6) - theta * theta / T(120);
  } else {
    c3 = (theta - dmath::sin(theta)) / (theta * theta * theta);
  }
  const Mat3<T> V = Mat3<T>::Identity() + detail::one_minus_cos_over_sq(theta) * S + c3 * (S * S);
  return Pose<T>{rotation_from_thetau(w), V * v};
}

/// Interaction matrix of theta-u: d(theta u)/dt = L_thetau w, with w the
/// angular velocity [rad/s] of the moving frame expressed in that frame, for
/// theta-u of aRb with b moving: L = I + theta/2 [u]x + (1 - sinc(theta) /
/// sinc^2(theta/2)) [u]x^2. The paper prints -theta/2, the form for w
/// expressed in the other frame; the sign here is the one a finite
/// difference of aRb exp([w t]x) confirms (tests/model/test_pose.cpp).
/// Either way L_thetau (theta u) = theta u, so C-PBVS is unaffected.
template <class T>
inline Mat3<T> interaction_thetau(const Vec3<T>& tu) {
  const T theta = dmath::sqrt(tu.squaredNorm());
  const Mat3<T> S = skew(tu);  // theta [u]x
  const T k = theta < detail::thetau_k_threshold<T>()
                  ? detail::thetau_k_series(theta)
                  : detail::thetau_k_direct(theta, detail::sinc(theta), detail::sinc(theta / T(2)));
  return Mat3<T>::Identity() + T(0.5) * S + k * (S * S);
}

}  // namespace mppi_vs
