// The paper's scene: four coplanar points and the two desired camera poses.
// Object frame o: the points lie in its z = 0 plane, z pointing away from the
// camera at rest.
#pragma once

#include <array>

#include "mppi_vs/model/pose.hpp"

namespace mppi_vs {

template <class T>
using ObjectPoints = std::array<Vec3<T>, kNumPoints>;

/// P1..P4 [m] in the object frame.
template <class T>
inline ObjectPoints<T> paper_object_points() {
  return {Vec3<T>(T(-0.1), T(-0.1), T(0)), Vec3<T>(T(0.1), T(-0.1), T(0)), Vec3<T>(T(0.1), T(0.1), T(0)),
          Vec3<T>(T(-0.1), T(0.1), T(0))};
}

/// Camera pose in the object frame from the paper's notation oPc = (t [m], theta-u [deg]).
template <class T>
inline Pose<T> pose_from_paper(T tx, T ty, T tz, T tux_deg, T tuy_deg, T tuz_deg) {
  return pose_from_translation_thetau(Vec3<T>(tx, ty, tz),
                                      Vec3<T>(deg2rad(tux_deg), deg2rad(tuy_deg), deg2rad(tuz_deg)));
}

/// oPc1* = ((0, 0, -0.75), (0, 0, 0)): object centred in the image.
template <class T>
inline Pose<T> paper_desired_pose_1() {
  return pose_from_paper(T(0), T(0), T(-0.75), T(0), T(0), T(0));
}
/// oPc2* = ((0.076, 0.202, -0.727), (10, -10, -15)): object near the top-right corner.
template <class T>
inline Pose<T> paper_desired_pose_2() {
  return pose_from_paper(T(0.076), T(0.202), T(-0.727), T(10), T(-10), T(-15));
}

}  // namespace mppi_vs
