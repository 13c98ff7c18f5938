// Depth estimate of the four points for IBVS CASE #0 and #3: initialized
// from the depths known at start, then propagated with the 3D point model
// (eq. 3), Z_dot = -v_z - w_x Y + w_y X, from the commanded camera twist.
#pragma once

#include <array>

#include "mppi_vs/model/camera.hpp"
#include "mppi_vs/model/math.hpp"

namespace mppi_vs {

template <class T>
struct DepthEstimator {
  std::array<T, kNumPoints> Z{};  ///< estimated depths [m]

  void reset(const std::array<Vec3<T>, kNumPoints>& cP) {
    for (int i = 0; i < kNumPoints; ++i) Z[i] = cP[i](2);
  }

  /// Every depth finite and positive. A drift below zero or a non-finite
  /// twist (propagate passes NaN on) makes the estimate unusable until reset.
  bool valid() const {
    for (int i = 0; i < kNumPoints; ++i)
      if (!(Z[i] > T(0)) || !dmath::is_finite(Z[i])) return false;
    return true;
  }

  /// Advances the estimate by dt [s] under the twist v_c (camera frame),
  /// with X, Y recovered from the measured pixels uv through cam_hat.
  void propagate(const Vec6<T>& v_c, const std::array<Vec2<T>, kNumPoints>& uv, const CameraIntrinsics<T>& cam_hat,
                 T dt) {
    for (int i = 0; i < kNumPoints; ++i) {
      const Vec2<T> xy = cam_hat.normalized_from_pixel(uv[i]);
      const T X = xy(0) * Z[i], Y = xy(1) * Z[i];
      Z[i] += dt * (-v_c(2) - v_c(3) * Y + v_c(4) * X);
    }
  }
};

}  // namespace mppi_vs
