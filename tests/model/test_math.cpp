// The project's elementary functions against libm (an independent
// implementation): within a few ulp over the ranges the code uses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mppi_vs/model/math.hpp"

namespace dm = mppi_vs::dmath;

namespace {

template <class T>
double ulp_error(T got, double want) {
  const double ulp = static_cast<double>(std::nextafter(static_cast<T>(want), std::numeric_limits<T>::infinity()) -
                                         static_cast<T>(want));
  return std::fabs(static_cast<double>(got) - want) / std::fabs(ulp);
}

// Sweeps [lo, hi] with n points; returns the worst ulp error of f against ref.
template <class T, class F, class R>
double worst_ulp(F f, R ref, double lo, double hi, int n) {
  double worst = 0.0;
  for (int i = 0; i <= n; ++i) {
    const T x = static_cast<T>(lo + (hi - lo) * i / n);
    const double want = ref(static_cast<double>(x));
    if (want == 0.0) continue;
    worst = std::fmax(worst, ulp_error<T>(f(x), want));
  }
  return worst;
}

}  // namespace

TEST(DeterministicMath, ExpDouble) {
  EXPECT_LE(worst_ulp<double>(
                dm::exp<double>, [](double x) { return std::exp(x); }, -700, 700, 20001),
            2.0);
  EXPECT_LE(worst_ulp<double>(
                dm::exp<double>, [](double x) { return std::exp(x); }, -1, 1, 20001),
            2.0);
}

TEST(DeterministicMath, ExpFloat) {
  EXPECT_LE(worst_ulp<float>(
                dm::exp<float>, [](double x) { return std::exp(x); }, -86, 88, 20001),
            2.0);
}

TEST(DeterministicMath, ExpSpecialValues) {
  EXPECT_EQ(dm::exp(0.0), 1.0);
  EXPECT_EQ(dm::exp(-1000.0), 0.0);
  EXPECT_TRUE(std::isinf(dm::exp(1000.0)));
  EXPECT_TRUE(std::isnan(dm::exp(std::nan(""))));
  EXPECT_EQ(dm::exp(-std::numeric_limits<float>::infinity()), 0.0f);
}

TEST(DeterministicMath, LogDouble) {
  EXPECT_LE(worst_ulp<double>(
                dm::log<double>, [](double x) { return std::log(x); }, 1e-6, 10, 20001),
            2.0);
  EXPECT_LE(worst_ulp<double>(
                dm::log<double>, [](double x) { return std::log(x); }, 10, 1e300, 20001),
            2.0);
  EXPECT_NEAR(dm::log(4.9e-320), std::log(4.9e-320), 1e-12);  // subnormal input
}

TEST(DeterministicMath, LogFloat) {
  EXPECT_LE(worst_ulp<float>(
                dm::log<float>, [](double x) { return std::log(x); }, 1e-30, 1e30, 20001),
            2.0);
  EXPECT_LE(worst_ulp<float>(
                dm::log<float>, [](double x) { return std::log(x); }, 0.5, 2.0, 20001),
            2.0);
}

TEST(DeterministicMath, LogSpecialValues) {
  EXPECT_TRUE(std::isinf(dm::log(0.0)) && dm::log(0.0) < 0);
  EXPECT_TRUE(std::isnan(dm::log(-1.0)));
  EXPECT_EQ(dm::log(1.0), 0.0);
}

TEST(DeterministicMath, SinCosDouble) {
  // Absolute error near the zeros of sin/cos, ulp elsewhere.
  for (int i = -20000; i <= 20000; ++i) {
    const double x = i * 0.0031;
    ASSERT_NEAR(dm::sin(x), std::sin(x), 2.5e-16) << x;
    ASSERT_NEAR(dm::cos(x), std::cos(x), 2.5e-16) << x;
  }
  EXPECT_LE(worst_ulp<double>(
                dm::sin<double>, [](double x) { return std::sin(x); }, -0.78, 0.78, 10001),
            2.0);
  EXPECT_LE(worst_ulp<double>(
                dm::cos<double>, [](double x) { return std::cos(x); }, -1.5, 1.5, 10001),
            2.0);
  EXPECT_NEAR(dm::sin(1e4), std::sin(1e4), 1e-12);
}

TEST(DeterministicMath, SinCosFloat) {
  for (int i = -20000; i <= 20000; ++i) {
    const float x = static_cast<float>(i) * 0.0031f;
    ASSERT_NEAR(dm::sin(x), std::sin(static_cast<double>(x)), 1.5e-7) << x;
    ASSERT_NEAR(dm::cos(x), std::cos(static_cast<double>(x)), 1.5e-7) << x;
  }
  EXPECT_TRUE(std::isnan(dm::sin(std::numeric_limits<float>::infinity())));
}

// From 3.3e9 rad on the quadrant count overflowed the int it is rounded to
// (undefined behaviour; on x86-64 a finite garbage value): now NaN, as for
// non-finite arguments and as lanes::sincos already was.
TEST(DeterministicMath, SinCosRefuseArgumentsTooLargeToReduce) {
  for (const float x : {3.3e9f, 1e10f, -4e9f, 3e38f}) {
    EXPECT_TRUE(std::isnan(dm::sin(x))) << x;
    EXPECT_TRUE(std::isnan(dm::cos(x))) << x;
  }
  EXPECT_TRUE(std::isnan(dm::sin(1e12)));
  EXPECT_TRUE(std::isnan(dm::cos(-1e12)));
  EXPECT_TRUE(std::isnan(dm::cos(std::numeric_limits<double>::quiet_NaN())));
  // Just below the bound the double kernel still reduces (its accuracy there is not claimed).
  EXPECT_LE(std::abs(dm::sin(3.29e9)), 1.0);
}

TEST(DeterministicMath, Atan2) {
  for (int i = 0; i < 3600; ++i) {
    const double a = -3.14159 + i * (2 * 3.14159 / 3600);
    for (double r : {1e-3, 1.0, 7e5}) {
      const double y = r * std::sin(a), x = r * std::cos(a);
      ASSERT_NEAR(dm::atan2(y, x), std::atan2(y, x), 4.5e-16) << a;
      const float yf = static_cast<float>(y), xf = static_cast<float>(x);
      const double want = std::atan2(static_cast<double>(yf), static_cast<double>(xf));
      ASSERT_LE(ulp_error<float>(dm::atan2(yf, xf), want), 2.0) << a;
    }
  }
  EXPECT_EQ(dm::atan2(0.0, 1.0), 0.0);
  EXPECT_NEAR(dm::atan2(0.0, -1.0), M_PI, 1e-16);
  EXPECT_NEAR(dm::atan2(-0.0, -1.0), -M_PI, 1e-16);
  EXPECT_NEAR(dm::atan2(1.0, 0.0), M_PI / 2, 1e-16);
  EXPECT_NEAR(dm::atan2(std::numeric_limits<double>::infinity(), 1.0), M_PI / 2, 1e-16);
  EXPECT_TRUE(std::isnan(dm::atan2(std::nan(""), 1.0)));
}
