// Kinematics of Inria's Afma6 gantry (ViSP's vpAfma6), see
// docs/afma6.md. q = (q0, q1, q2) prismatic [m], (q3, q4, q5)
// revolute [rad]. Frames: f the robot base, e the end effector, c the camera.
#pragma once

#include "mppi_vs/model/pinv.hpp"
#include "mppi_vs/model/pose.hpp"

namespace mppi_vs::afma6 {

template <class T>
using Joints = Vec6<T>;

/// Joint position limits [m, rad].
template <class T>
struct JointLimits {
  Joints<T> q_min;
  Joints<T> q_max;

  /// The limits of ViSP releases before 3.7, which the paper's simulator used.
  static JointLimits legacy() {
    JointLimits l;
    l.q_min << T(-0.6501), T(-0.6001), T(-0.5001), T(-2.7301), T(-0.1001), T(-1.5901);
    l.q_max << T(0.7001), T(0.5201), T(0.4601), T(2.7301), T(2.4801), T(1.5901);
    return l;
  }
  /// The limits of ViSP >= 3.7 (q0, q1 and the lower q4 bound changed).
  static JointLimits visp37() {
    JointLimits l = legacy();
    l.q_min(0) = T(-0.7501);
    l.q_max(0) = T(0.6001);
    l.q_min(1) = T(-0.6501);
    l.q_max(1) = T(0.6701);
    l.q_min(4) = T(-0.3001);
    return l;
  }
  bool contains(const Joints<T>& q) const {
    for (int i = 0; i < 6; ++i)
      if (!(q(i) >= q_min(i) && q(i) <= q_max(i))) return false;
    return true;
  }
};

/// The twist bounds of the Afma6's velocity controller, which scales a camera
/// twist into them (ViSP's realistic simulator; docs/afma6.md): translation
/// [m/s], rotation [rad/s], and each joint's rate [m/s or rad/s].
template <class T>
inline constexpr T kMaxTranslationSpeed = T(0.2);
template <class T>
inline constexpr T kMaxRotationSpeed = T(0.7);
template <class T>
inline constexpr T kMaxJointRate = T(0.7);

/// Coupling between the last two joints: q5' = q5 - kCoupling * q4.
template <class T>
inline constexpr T kCoupling = T(0.009091);
/// Offset of the wrist from the gantry carriage [m].
template <class T>
inline constexpr T kOffsetL = T(-0.06924);

namespace detail {
template <class T>
inline Mat3<T> rot_x(T a) {
  const T c = dmath::cos(a), s = dmath::sin(a);
  Mat3<T> R;
  R << T(1), T(0), T(0), T(0), c, -s, T(0), s, c;
  return R;
}
template <class T>
inline Mat3<T> rot_y(T a) {
  const T c = dmath::cos(a), s = dmath::sin(a);
  Mat3<T> R;
  R << c, T(0), s, T(0), T(1), T(0), -s, T(0), c;
  return R;
}
template <class T>
inline Mat3<T> rot_z(T a) {
  const T c = dmath::cos(a), s = dmath::sin(a);
  Mat3<T> R;
  R << c, -s, T(0), s, c, T(0), T(0), T(0), T(1);
  return R;
}
// fRe(q3, 0, 0) = Rz(q3) M0: M0 permutes the axes (x_e = z_f at rest).
template <class T>
inline Mat3<T> m0() {
  Mat3<T> M;
  M << T(0), T(1), T(0), T(0), T(0), T(1), T(1), T(0), T(0);
  return M;
}
}  // namespace detail

/// Camera pose on the end effector, eMc (ViSP's default Afma6 tool): rotation
/// Rxyz = (164.35, 89.64, -73.05) deg, translation (0.0117, 0.0033, 0.2272) m.
template <class T>
inline Pose<T> eMc() {
  using detail::rot_x;
  using detail::rot_y;
  using detail::rot_z;
  const Mat3<T> R = rot_x(deg2rad(T(164.35))) * rot_y(deg2rad(T(89.64))) * rot_z(deg2rad(T(-73.05)));
  return Pose<T>{R, Vec3<T>(T(0.0117), T(0.0033), T(0.2272))};
}

/// Forward kinematics fMe(q). The rotation factors as
/// fRe = Rz(q3) M0 Ry(q4) Rz(q5'), which also gives the joint axes.
template <class T>
inline Pose<T> fMe(const Joints<T>& q) {
  const T q5p = q(5) - kCoupling<T> * q(4);
  Pose<T> M;
  M.R = detail::rot_z(q(3)) * detail::m0<T>() * detail::rot_y(q(4)) * detail::rot_z(q5p);
  M.t = Vec3<T>(q(0) + kOffsetL<T> * dmath::cos(q(3)), q(1) + kOffsetL<T> * dmath::sin(q(3)), q(2));
  return M;
}

/// Camera pose in the robot frame, fMc(q) = fMe(q) eMc.
template <class T>
inline Pose<T> fMc(const Joints<T>& q) {
  return fMe(q) * eMc<T>();
}

/// Robot Jacobian eJe(q): the end-effector twist (v [m/s], w [rad/s]),
/// expressed in the end-effector frame, is eJe * q_dot.
template <class T>
inline Mat6<T> eJe(const Joints<T>& q) {
  const T c1 = dmath::cos(q(3)), s1 = dmath::sin(q(3));
  const T c2 = dmath::cos(q(4)), s2 = dmath::sin(q(4));
  Mat6<T> fJe = Mat6<T>::Zero();
  fJe(0, 0) = T(1);
  fJe(1, 1) = T(1);
  fJe(2, 2) = T(1);
  fJe(0, 3) = -kOffsetL<T> * s1;
  fJe(1, 3) = kOffsetL<T> * c1;
  const Vec3<T> axis3(T(0), T(0), T(1));
  const Vec3<T> axis4(c1, s1, T(0));
  const Vec3<T> axis5(-s1 * c2, c1 * c2, s2);
  fJe.template block<3, 1>(3, 3) = axis3;
  fJe.template block<3, 1>(3, 4) = axis4 - kCoupling<T> * axis5;
  fJe.template block<3, 1>(3, 5) = axis5;
  const Mat3<T> eRf = fMe(q).R.transpose();
  Mat6<T> J;
  J.template topRows<3>() = eRf * fJe.template topRows<3>();
  J.template bottomRows<3>() = eRf * fJe.template bottomRows<3>();
  return J;
}

/// Twist transform eVc: the end-effector twist (in e) of a camera twist (in c).
template <class T>
inline Mat6<T> eVc(const Pose<T>& e_M_c) {
  Mat6<T> V = Mat6<T>::Zero();
  V.template topLeftCorner<3, 3>() = e_M_c.R;
  V.template topRightCorner<3, 3>() = skew(e_M_c.t) * e_M_c.R;
  V.template bottomRightCorner<3, 3>() = e_M_c.R;
  return V;
}

/// The joint rates of a camera twist at q, q_dot = pinv(eJe(q)) eVc v_c (the
/// simulator's map before its saturation): column j is q_dot [m/s, rad/s]
/// for a unit v_c component j (camera frame, m/s then rad/s).
template <class T>
inline Mat6<T> qdot_of_camera_twist(const Joints<T>& q) {
  Mat6<T> J_pinv;
  pseudo_inverse<T, 6, 6>(eJe(q), J_pinv, T(1e-6));
  return J_pinv * eVc(eMc<T>());
}

/// Result of the inverse kinematics.
template <class T>
struct IkResult {
  bool ok = false;        ///< a solution inside the limits was found
  int num_solutions = 0;  ///< solutions found before the limit check (0..2)
  Joints<T> q = Joints<T>::Zero();
};

/// Inverse kinematics of fMe. Of the (at most two) solutions, returns the one
/// inside the limits whose wrist joints q3..q5 are nearest q_near. At the
/// wrist singularity (approach axis vertical) q3 is taken from q_near.
template <class T>
inline IkResult<T> inverse_kinematics(const Pose<T>& f_M_e, const Joints<T>& q_near, const JointLimits<T>& limits) {
  const Mat3<T>& R = f_M_e.R;
  const T kPiT = kPi<T>;
  T q3_candidates[2];
  int n = 0;
  const T r02 = R(0, 2), r12 = R(1, 2);
  if (dmath::sqrt(r02 * r02 + r12 * r12) < T(1e-9)) {
    q3_candidates[n++] = q_near(3);
  } else {
    const T a = dmath::atan2(-r02, r12);  // approach axis = (-s1 c2, c1 c2, s2), c2 > 0
    q3_candidates[n++] = a;
    q3_candidates[n++] = a > T(0) ? a - kPiT : a + kPiT;  // c2 < 0
  }
  IkResult<T> best;
  best.num_solutions = n;
  T best_dist = std::numeric_limits<T>::infinity();
  for (int i = 0; i < n; ++i) {
    const T q3 = q3_candidates[i];
    // M = Ry(q4) Rz(q5') = M0^T Rz(q3)^T fRe
    const Mat3<T> M = detail::m0<T>().transpose() * detail::rot_z(q3).transpose() * R;
    const T q4 = dmath::atan2(M(0, 2), M(2, 2));
    const T q5p = dmath::atan2(M(1, 0), M(1, 1));
    Joints<T> q;
    q(3) = q3;
    q(4) = q4;
    q(5) = q5p + kCoupling<T> * q4;
    q(0) = f_M_e.t(0) - kOffsetL<T> * dmath::cos(q3);
    q(1) = f_M_e.t(1) - kOffsetL<T> * dmath::sin(q3);
    q(2) = f_M_e.t(2);
    if (!limits.contains(q)) continue;
    const T dist = (q.template tail<3>() - q_near.template tail<3>()).squaredNorm();
    if (dist < best_dist) {
      best_dist = dist;
      best.ok = true;
      best.q = q;
    }
  }
  return best;
}

/// Where the paper's object sits in the robot frame: fMo = translation (0, 0, 1) m.
template <class T>
inline Pose<T> fMo() {
  return Pose<T>{Mat3<T>::Identity(), Vec3<T>(T(0), T(0), T(1))};
}

}  // namespace mppi_vs::afma6
