#include "mppi_vs/sim/camera_sim.hpp"

namespace mppi_vs::sim {

CameraView CameraSim::view(const Pose<double>& oMc) const {
  CameraView v;
  v.cMo = oMc.inverse();
  v.all_visible = true;
  for (int i = 0; i < kNumPoints; ++i) {
    v.cP[i] = v.cMo.apply(oP_[i]);
    if (!(v.cP[i](2) > 0.0)) {
      v.all_visible = false;
      v.uv[i].setZero();
      continue;
    }
    v.uv[i] = cam_.project(v.cP[i]);
    if (!cam_.in_image(v.uv[i])) v.all_visible = false;
  }
  return v;
}

FeatureFrame<float> CameraSim::measure(const CameraView& view, std::uint32_t sequence) {
  FeatureFrame<float> f;
  f.sequence = sequence;
  f.visible_mask = view.all_visible ? FeatureFrame<float>::kAllVisible : 0u;
  for (int i = 0; i < kNumPoints; ++i) {
    Vec2<double> uv = view.uv[i];
    Vec3<double> cP = view.cP[i];
    if (noise_.pixel_px > 0.0)
      for (int k = 0; k < 2; ++k) uv(k) += rng_.uniform(-noise_.pixel_px, noise_.pixel_px);
    if (noise_.point_m > 0.0)
      for (int k = 0; k < 3; ++k) cP(k) += rng_.uniform(-noise_.point_m, noise_.point_m);
    f.uv[i] = uv.cast<float>();
    f.cP[i] = cP.cast<float>();
  }
  f.cMo = view.cMo.cast<float>();  // pose estimate: taken noise-free (no test perturbs it)
  return f;
}

}  // namespace mppi_vs::sim
