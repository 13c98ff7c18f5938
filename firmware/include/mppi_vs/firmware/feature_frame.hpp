// What the feature sensor hands the controller once per control period, and
// the servoing target the controller is given at start.
#pragma once

#include <array>
#include <cstdint>

#include "mppi_vs/firmware/status.hpp"
#include "mppi_vs/model/camera.hpp"
#include "mppi_vs/model/scene.hpp"

namespace mppi_vs {

/// One measurement of the four points.
template <class T>
struct FeatureFrame {
  std::uint32_t sequence = 0;          ///< frame counter of the sensor
  std::uint64_t stamp_ns = 0;          ///< capture time, on the control loop's clock [ns]
  std::uint32_t visible_mask = 0xFu;   ///< bit i set: point i is tracked
  std::array<Vec2<T>, kNumPoints> uv;  ///< pixel coordinates (u, v) [px]
  std::array<Vec3<T>, kNumPoints> cP;  ///< the points in the camera frame [m]
  Pose<T> cMo;                         ///< object pose in the camera frame

  static constexpr std::uint32_t kAllVisible = (1u << kNumPoints) - 1u;
};

namespace detail {
// The four points' pixels and camera-frame points and a pose: every value
// finite (kNonFiniteInput), every depth positive (kInvalidDepth).
template <class T>
inline Status validate_points_and_pose(const std::array<Vec2<T>, kNumPoints>& uv,
                                       const std::array<Vec3<T>, kNumPoints>& cP, const Pose<T>& M) {
  for (int i = 0; i < kNumPoints; ++i) {
    if (!all_finite(uv[i]) || !all_finite(cP[i])) return Status::kNonFiniteInput;
    if (!(cP[i](2) > T(0))) return Status::kInvalidDepth;
  }
  if (!all_finite(M.R) || !all_finite(M.t)) return Status::kNonFiniteInput;
  return Status::kOk;
}
}  // namespace detail

/// The tracked points (visible_mask) and the pose: every value finite
/// (kNonFiniteInput), every depth positive (kInvalidDepth); hidden points are
/// not looked at.
template <class T>
inline Status validate_tracked(const FeatureFrame<T>& f) {
  for (int i = 0; i < kNumPoints; ++i) {
    if ((f.visible_mask & (1u << i)) == 0u) continue;
    if (!all_finite(f.uv[i]) || !all_finite(f.cP[i])) return Status::kNonFiniteInput;
    if (!(f.cP[i](2) > T(0))) return Status::kInvalidDepth;
  }
  if (!all_finite(f.cMo.R) || !all_finite(f.cMo.t)) return Status::kNonFiniteInput;
  return Status::kOk;
}

/// Checks that a frame can be used: all points tracked, every value finite,
/// depths positive.
template <class T>
inline Status validate_frame(const FeatureFrame<T>& f) {
  if ((f.visible_mask & FeatureFrame<T>::kAllVisible) != FeatureFrame<T>::kAllVisible) return Status::kFeatureLost;
  return detail::validate_points_and_pose(f.uv, f.cP, f.cMo);
}

/// The desired features s*, in the three representations the schemes use.
template <class T>
struct VisualTarget {
  std::array<Vec2<T>, kNumPoints> uv;  ///< desired pixels s* [px] (taught image)
  std::array<Vec3<T>, kNumPoints> cP;  ///< desired points in the camera frame [m]
  Pose<T> cdMo;                        ///< desired object pose in the camera frame
};

/// Checks that a target can be servoed to: every value finite, depths
/// positive; kNonFiniteInput or kInvalidDepth otherwise.
template <class T>
inline Status validate_target(const VisualTarget<T>& t) {
  return detail::validate_points_and_pose(t.uv, t.cP, t.cdMo);
}

/// Target seen from the desired camera pose oMcd through the camera cam
/// ("teach by showing": s* is what the real camera images there).
template <class T>
inline VisualTarget<T> make_target(const Pose<T>& oMcd, const ObjectPoints<T>& oP, const CameraIntrinsics<T>& cam) {
  VisualTarget<T> target;
  target.cdMo = oMcd.inverse();
  for (int i = 0; i < kNumPoints; ++i) {
    target.cP[i] = target.cdMo.apply(oP[i]);
    target.uv[i] = cam.project(target.cP[i]);
  }
  return target;
}

}  // namespace mppi_vs
