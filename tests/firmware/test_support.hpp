// Frames and targets for the firmware tests, computed in double from poses.
#pragma once

#include "mppi_vs/firmware/feature_frame.hpp"

namespace mppi_vs::test {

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
