// Frames and targets for the firmware tests, computed in double from poses.
#pragma once

#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/model/scene.hpp"

namespace mppi_vs::test {

/// The MPPI tests' task (oMc): the paper's desired pose Pc1* and a start
/// about 0.27 m and 31 deg from it (t [m], theta-u [deg] as the paper writes).
inline const Pose<double> kGoal = paper_desired_pose_1<double>();
inline const Pose<double> kStart = pose_from_paper(0.1, -0.05, -1.0, 5.0, -8.0, 30.0);

/// The frame the paper's camera measures at oMc, in float as on the board.
inline FeatureFrame<float> frame_at(const Pose<double>& oMc) {
  const auto cam = CameraIntrinsics<double>::paper();
  const Pose<double> cMo = oMc.inverse();
  FeatureFrame<float> f;
  for (int i = 0; i < kNumPoints; ++i) {
    const Vec3<double> cP = cMo.apply(paper_object_points<double>()[static_cast<std::size_t>(i)]);
    f.cP[static_cast<std::size_t>(i)] = cP.cast<float>();
    f.uv[static_cast<std::size_t>(i)] = cam.project(cP).cast<float>();
  }
  f.cMo = cMo.cast<float>();
  return f;
}

inline VisualTarget<float> target_at(const Pose<double>& oMcd) {
  const VisualTarget<double> t = make_target(oMcd, paper_object_points<double>(), CameraIntrinsics<double>::paper());
  VisualTarget<float> f;
  for (std::size_t i = 0; i < kNumPoints; ++i) {
    f.uv[i] = t.uv[i].cast<float>();
    f.cP[i] = t.cP[i].cast<float>();
  }
  f.cdMo = t.cdMo.cast<float>();
  return f;
}

}  // namespace mppi_vs::test
