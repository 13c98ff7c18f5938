// Velocity bounds on the camera twist (v [m/s], w [rad/s]).
#pragma once

#include "mppi_vs/model/math.hpp"
#include "mppi_vs/model/types.hpp"

namespace mppi_vs {

/// Scales the whole twist down, keeping its direction, so that every
/// |v_i| <= v_max and |w_i| <= w_max (what the Afma6 controller does). The
/// product a * (bound / a) can round one ulp above the bound, so the result
/// is clamped too (found by the fuzzer: |v| = v_max + 1 ulp).
template <class T>
inline Vec6<T> saturate_twist_scaled(const Vec6<T>& v, T v_max, T w_max) {
  T scale = T(1);
  for (int i = 0; i < 6; ++i) {
    const T bound = i < 3 ? v_max : w_max;
    const T a = dmath::abs(v(i));
    if (a > bound && bound / a < scale) scale = bound / a;
  }
  Vec6<T> out = v * scale;
  for (int i = 0; i < 6; ++i) {
    const T bound = i < 3 ? v_max : w_max;
    out(i) = out(i) > bound ? bound : (out(i) < -bound ? -bound : out(i));
  }
  return out;
}

}  // namespace mppi_vs
