// Deterministic elementary functions: exp, log, sin, cos, atan2, sqrt.
//
// libm differs between glibc, newlib and picolibc in the last bits, and GCC
// folds libm calls on constants at compile time, so code that must give the
// same bits on x86-64, aarch64 and Cortex-M7 uses these instead. They are
// built from + - * / and integer bit manipulation only (sqrt is IEEE
// correctly rounded on every target), so with -ffp-contract=off every target
// computes exactly the same result. Accuracy is about 1-2 ulp on the ranges
// stated per function; that is checked against libm in tests/model.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace mppi_vs::dmath {

namespace detail {

template <class T>
struct Bits;
template <>
struct Bits<float> {
  using U = std::uint32_t;
  static constexpr int kMantissa = 23;
  static constexpr int kBias = 127;
};
template <>
struct Bits<double> {
  using U = std::uint64_t;
  static constexpr int kMantissa = 52;
  static constexpr int kBias = 1023;
};

template <class T>
inline typename Bits<T>::U to_bits(T x) {
  typename Bits<T>::U u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}
template <class T>
inline T from_bits(typename Bits<T>::U u) {
  T x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

// 2^n for n in the normal exponent range.
template <class T>
inline T pow2i(int n) {
  using U = typename Bits<T>::U;
  return from_bits<T>(static_cast<U>(static_cast<U>(n + Bits<T>::kBias) << Bits<T>::kMantissa));
}

// Round to nearest integer, ties away from zero; |x| must fit in int.
template <class T>
inline int round_to_int(T x) {
  // x + 0.5 with the sign of x (x + (-0.5) is x - 0.5 bit for bit; -0 gives 0
  // either way): bit operations, not a branch, so that lane loops vectorize.
  using U = typename Bits<T>::U;
  const U sign = to_bits(x) & (U(1) << (8 * sizeof(T) - 1));
  return static_cast<int>(x + from_bits<T>(to_bits(T(0.5)) | sign));
}

template <class T>
constexpr bool kIsDouble = std::is_same_v<T, double>;

}  // namespace detail

template <class T>
inline bool is_nan(T x) {
  return x != x;  // NOLINT(misc-redundant-expression): IEEE 754's NaN test, no libm
}
/// True for any value that is neither NaN nor infinite.
template <class T>
inline bool is_finite(T x) {
  return (x - x) == (x - x);  // NOLINT(misc-redundant-expression): inf - inf and NaN are NaN
}
template <class T>
inline T abs(T x) {
  return x < T(0) ? -x : x;
}
/// Correctly rounded square root (IEEE), identical on every target.
template <class T>
inline T sqrt(T x) {
  return std::sqrt(x);
}

/// e^x. Results below the smallest normal number are flushed to 0.
namespace detail {
template <class T>
constexpr T kExpMaxArg = kIsDouble<T> ? T(709.0) : T(88.5);
template <class T>
constexpr T kExpMinArg = kIsDouble<T> ? T(-708.0) : T(-87.0);
// e^x = p 2^k for x inside [kExpMinArg, kExpMaxArg]: returns p, sets k.
template <class T>
inline T exp_kernel(T x, int& k) {
  constexpr bool kD = kIsDouble<T>;
  // Cody-Waite: ln2 split so that k * kLn2Hi is exact.
  const T kLn2Hi = kD ? T(6.93147180369123816490e-01) : T(0.693145751953125);
  const T kLn2Lo = kD ? T(1.90821492927058770002e-10) : T(1.428606765330187045e-06);
  const T kLog2e = T(1.44269504088896338700);
  k = round_to_int(x * kLog2e);
  const T kf = static_cast<T>(k);
  const T r = (x - kf * kLn2Hi) - kf * kLn2Lo;  // |r| <= 0.35
  // Taylor series in Horner form: 1 + r (1 + r/2 (1 + r/3 (...)))
  const int terms = kD ? 14 : 8;
  T p = T(1);
  for (int n = terms; n >= 1; --n) p = T(1) + p * r / static_cast<T>(n);
  return p;
}
}  // namespace detail

template <class T>
inline T exp(T x) {
  static_assert(std::is_floating_point_v<T>, "exp: floating-point only");
  constexpr bool kD = detail::kIsDouble<T>;
  if (is_nan(x)) return x;
  if (x > detail::kExpMaxArg<T>) return std::numeric_limits<T>::infinity();
  if (x < detail::kExpMinArg<T>) return T(0);
  int k = 0;
  const T p = detail::exp_kernel(x, k);
  // k in [-1022, 1023] for double, [-126, 127] for float, by the range checks.
  if (k > (kD ? 1023 : 127)) return p * detail::pow2i<T>(k - 1) * T(2);
  if (k < (kD ? -1022 : -126)) return p * detail::pow2i<T>(k + 1) * T(0.5);
  return p * detail::pow2i<T>(k);
}

/// Natural logarithm. log(0) = -inf, log(x < 0) = NaN.
template <class T>
inline T log(T x) {
  static_assert(std::is_floating_point_v<T>, "log: floating-point only");
  using B = detail::Bits<T>;
  using U = typename B::U;
  constexpr bool kD = detail::kIsDouble<T>;
  if (is_nan(x) || x < T(0)) return std::numeric_limits<T>::quiet_NaN();
  if (x == T(0)) return -std::numeric_limits<T>::infinity();
  if (!is_finite(x)) return x;
  int e = 0;
  if (x < std::numeric_limits<T>::min()) {  // subnormal: scale into the normal range
    x *= detail::pow2i<T>(B::kMantissa);
    e -= B::kMantissa;
  }
  const U bits = detail::to_bits(x);
  e += static_cast<int>(bits >> B::kMantissa) - B::kBias;
  const U mant_mask = (U(1) << B::kMantissa) - U(1);
  T m = detail::from_bits<T>((bits & mant_mask) | (static_cast<U>(B::kBias) << B::kMantissa));
  if (m > T(1.41421356237309504880)) {  // m in [sqrt(1/2), sqrt(2)]
    m *= T(0.5);
    ++e;
  }
  // log(m) = 2 atanh(s), s = (m-1)/(m+1), |s| <= 0.1716
  const T s = (m - T(1)) / (m + T(1));
  const T z = s * s;
  const int terms = kD ? 12 : 6;
  T series = T(0);
  for (int n = terms; n >= 1; --n) series = z * (T(1) / static_cast<T>(2 * n + 1) + series);
  const T log_m = T(2) * s + T(2) * s * series;
  const T kLn2Hi = kD ? T(6.93147180369123816490e-01) : T(0.693145751953125);
  const T kLn2Lo = kD ? T(1.90821492927058770002e-10) : T(1.428606765330187045e-06);
  const T ef = static_cast<T>(e);
  return ef * kLn2Hi + (log_m + ef * kLn2Lo);
}

namespace detail {

// Kernels on |r| <= pi/4.
template <class T>
inline T sin_kernel(T r) {
  const T z = r * r;
  const int terms = kIsDouble<T> ? 9 : 5;  // up to r^19 / r^11
  T p = T(1);
  for (int n = terms; n >= 1; --n) p = T(1) - p * z / static_cast<T>((2 * n) * (2 * n + 1));
  return r * p;
}
template <class T>
inline T cos_kernel(T r) {
  const T z = r * r;
  const int terms = kIsDouble<T> ? 9 : 6;
  T p = T(1);
  for (int n = terms; n >= 1; --n) p = T(1) - p * z / static_cast<T>((2 * n - 1) * (2 * n));
  return p;
}

// The largest argument of sin and cos, exclusive: from 3.3e9 on, the
// quadrant count x 2/pi no longer fits the int of round_to_int (2^31 pi/2 =
// 3.37e9), a float-to-int overflow (undefined behaviour), so they return NaN
// there, and lanes::sincos the same, bit for bit. Far beyond any accuracy.
template <class T>
constexpr T kMaxTrigArg = T(3.3e9);

// x = k pi/2 + r with |r| <= pi/4; returns k mod 4. Accurate for |x| < 1e5
// (double) and |x| < 6000 (float); |x| < kMaxTrigArg.
template <class T>
inline int reduce_pio2(T x, T& r) {
  constexpr bool kD = kIsDouble<T>;
  const T k2OverPi = T(6.36619772367581382433e-01);
  const int k = round_to_int(x * k2OverPi);
  const T kf = static_cast<T>(k);
  if constexpr (kD) {
    r = ((x - kf * 1.57079632673412561417e+00) - kf * 6.07710050630396597660e-11) - kf * 2.02226624879595063154e-21;
  } else {
    // Four 12-bit parts: k * part is exact for |k| < 4096.
    r = (((x - kf * 1.5703125f) - kf * 4.837512969970703125e-04f) - kf * 7.549533620476723e-08f) -
        kf * 2.5632829192545614e-12f;
  }
  return k & 3;
}

}  // namespace detail

/// sin(x), x in radians; accurate for |x| < 1e5 (float: 6000), NaN for
/// |x| >= 3.3e9 (kMaxTrigArg) and for non-finite x.
template <class T>
inline T sin(T x) {
  if (!(abs(x) < detail::kMaxTrigArg<T>)) return std::numeric_limits<T>::quiet_NaN();
  T r;
  switch (detail::reduce_pio2(x, r)) {
    case 0: return detail::sin_kernel(r);
    case 1: return detail::cos_kernel(r);
    case 2: return -detail::sin_kernel(r);
    default: return -detail::cos_kernel(r);
  }
}

/// cos(x), x in radians; accurate for |x| < 1e5 (float: 6000), NaN for
/// |x| >= 3.3e9 (kMaxTrigArg) and for non-finite x.
template <class T>
inline T cos(T x) {
  if (!(abs(x) < detail::kMaxTrigArg<T>)) return std::numeric_limits<T>::quiet_NaN();
  T r;
  switch (detail::reduce_pio2(x, r)) {
    case 0: return detail::cos_kernel(r);
    case 1: return -detail::sin_kernel(r);
    case 2: return -detail::cos_kernel(r);
    default: return detail::sin_kernel(r);
  }
}

/// atan2(y, x) in (-pi, pi]; atan2(0, 0) = 0. The float version computes in
/// double (off the hot paths; the half-angle steps cost float accuracy).
template <class T>
inline T atan2(T y, T x) {
  if constexpr (std::is_same_v<T, float>) {
    return static_cast<float>(atan2<double>(static_cast<double>(y), static_cast<double>(x)));
  }
  if (is_nan(x) || is_nan(y)) return std::numeric_limits<T>::quiet_NaN();
  const T kPi = T(3.14159265358979323846);
  const T kPio2 = T(1.57079632679489661923);
  const T ax = abs(x), ay = abs(y);
  if (ax == T(0) && ay == T(0)) return std::signbit(x) ? (std::signbit(y) ? -kPi : kPi) : y;
  T t;
  if (!is_finite(ax) || !is_finite(ay)) {
    if (!is_finite(ax) && !is_finite(ay))
      t = kPio2 * T(0.5);
    else
      t = is_finite(ax) ? kPio2 : T(0);
  } else {
    const bool swap = ay > ax;
    T a = swap ? ax / ay : ay / ax;  // a in [0, 1]
    // Two half-angle steps, atan(a) = 2 atan(a / (1 + sqrt(1 + a^2))): |a| <= tan(pi/16).
    a = a / (T(1) + sqrt(T(1) + a * a));
    a = a / (T(1) + sqrt(T(1) + a * a));
    const T z = a * a;
    const int terms = detail::kIsDouble<T> ? 12 : 6;
    T series = T(0);
    for (int n = terms; n >= 1; --n) {
      const T c = T(1) / static_cast<T>(2 * n + 1);
      series = z * ((n % 2 == 1 ? -c : c) + series);
    }
    t = T(4) * (a + a * series);
    if (swap) t = kPio2 - t;
  }
  if (x < T(0)) t = kPi - t;
  return std::signbit(y) ? -t : t;
}

}  // namespace mppi_vs::dmath
