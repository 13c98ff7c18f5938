// Fixed-size Eigen types used throughout model/ and firmware/. Fixed sizes
// never touch the heap.
#pragma once

#include <Eigen/Core>

namespace mppi_vs {

template <class T, int R, int C>
using Mat = Eigen::Matrix<T, R, C>;
template <class T, int N>
using Vec = Eigen::Matrix<T, N, 1>;
template <class T>
using Vec2 = Vec<T, 2>;
template <class T>
using Vec3 = Vec<T, 3>;
template <class T>
using Vec6 = Vec<T, 6>;
template <class T>
using Mat3 = Mat<T, 3, 3>;
template <class T>
using Mat6 = Mat<T, 6, 6>;

/// Number of point features of the paper's target (four coplanar points).
inline constexpr int kNumPoints = 4;

/// Skew-symmetric matrix [w]x, so that [w]x p = w x p.
template <class T>
inline Mat3<T> skew(const Vec3<T>& w) {
  Mat3<T> S;
  S << T(0), -w(2), w(1), w(2), T(0), -w(0), -w(1), w(0), T(0);
  return S;
}

template <class T>
inline Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return Vec3<T>(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0));
}

/// True if every coefficient is finite (no NaN, no infinity).
template <class Derived>
inline bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    const auto x = m.coeff(i);
    if (!((x - x) == (x - x))) return false;  // NOLINT(misc-redundant-expression): NaN for inf and NaN
  }
  return true;
}

template <class T>
inline constexpr T kPi = T(3.14159265358979323846);

template <class T>
inline constexpr T deg2rad(T deg) {
  return deg * (kPi<T> / T(180));
}
template <class T>
inline constexpr T rad2deg(T rad) {
  return rad * (T(180) / kPi<T>);
}

}  // namespace mppi_vs
