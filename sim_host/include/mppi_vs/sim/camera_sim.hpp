// The simulated eye-in-hand camera: true intrinsics, the paper's four
// points, and the optional sensor noise of Test 14 (uniform +-1 px on the
// pixels, +-0.5 cm on the 3D points), seeded.
#pragma once

#include <cstdint>

#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/firmware/rng.hpp"

namespace mppi_vs::sim {

/// Half-widths of the uniform measurement noise.
struct SensorNoise {
  double pixel_px = 0.0;  ///< on u and v [px]
  double point_m = 0.0;   ///< on X, Y, Z of each 3D point [m]
};

/// What the camera sees, without noise.
struct CameraView {
  std::array<Vec3<double>, kNumPoints> cP;  ///< points in the camera frame [m]
  std::array<Vec2<double>, kNumPoints> uv;  ///< their pixels [px]
  Pose<double> cMo;
  bool all_visible = false;  ///< every point in front of the camera and inside the image
};

class CameraSim {
 public:
  CameraSim(const CameraIntrinsics<double>& cam, const ObjectPoints<double>& oP, const SensorNoise& noise,
            std::uint64_t seed)
      : cam_(cam), oP_(oP), noise_(noise), rng_(seed) {}

  /// The true view from the camera pose oMc (object frame).
  CameraView view(const Pose<double>& oMc) const;

  /// The measured frame the controller receives (noise added, float).
  FeatureFrame<float> measure(const CameraView& view, std::uint32_t sequence);

  const CameraIntrinsics<double>& intrinsics() const { return cam_; }
  const ObjectPoints<double>& object_points() const { return oP_; }

 private:
  CameraIntrinsics<double> cam_;
  ObjectPoints<double> oP_;
  SensorNoise noise_;
  Xorshift128Plus rng_;
};

}  // namespace mppi_vs::sim
