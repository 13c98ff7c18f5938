// Pinhole camera without distortion (the paper's camera model, eq. 4).
#pragma once

#include "mppi_vs/model/types.hpp"

namespace mppi_vs {

/// Intrinsics Gamma = (fu, fv, u0, v0) [px] and the image size [px].
/// fu = f / rho_u, fv = f / rho_v with f the focal length and rho the pixel size.
template <class T>
struct CameraIntrinsics {
  T fu = T(840);
  T fv = T(840);
  T u0 = T(320);
  T v0 = T(240);
  T width = T(640);
  T height = T(480);

  /// Focal lengths positive and all of Gamma finite: what the laws and the
  /// depth propagation divide by and subtract.
  bool valid() const { return fu > T(0) && fv > T(0) && all_finite(Vec2<T>(fu, fv)) && all_finite(Vec2<T>(u0, v0)); }

  /// The paper's camera: 640 x 480 px, f = 8.4 mm, fu = fv = 840 px.
  static CameraIntrinsics paper() { return CameraIntrinsics{}; }

  /// A controller's estimate of these intrinsics with relative errors (the
  /// paper's Tests 15-17): f scaled by (1 + df), the pixel sizes by
  /// (1 + drho_u), (1 + drho_v), the principal point by (1 + du0), (1 + dv0).
  CameraIntrinsics with_errors(T df, T drho_u, T drho_v, T du0, T dv0) const {
    CameraIntrinsics c = *this;
    c.fu = fu * (T(1) + df) / (T(1) + drho_u);
    c.fv = fv * (T(1) + df) / (T(1) + drho_v);
    c.u0 = u0 * (T(1) + du0);
    c.v0 = v0 * (T(1) + dv0);
    return c;
  }

  /// Pixel (u, v) of normalized image coordinates (x, y) = (X/Z, Y/Z).
  Vec2<T> pixel_from_normalized(const Vec2<T>& xy) const { return Vec2<T>(fu * xy(0) + u0, fv * xy(1) + v0); }
  /// Normalized coordinates of a pixel.
  Vec2<T> normalized_from_pixel(const Vec2<T>& uv) const { return Vec2<T>((uv(0) - u0) / fu, (uv(1) - v0) / fv); }
  /// Pixel of a point in the camera frame [m]; requires Z > 0.
  Vec2<T> project(const Vec3<T>& cP) const { return pixel_from_normalized(Vec2<T>(cP(0) / cP(2), cP(1) / cP(2))); }
  /// True if the pixel lies in [0, width] x [0, height].
  bool in_image(const Vec2<T>& uv) const { return uv(0) >= T(0) && uv(0) <= width && uv(1) >= T(0) && uv(1) <= height; }

  template <class U>
  CameraIntrinsics<U> cast() const {
    return CameraIntrinsics<U>{U(fu), U(fv), U(u0), U(v0), U(width), U(height)};
  }
};

}  // namespace mppi_vs
