// MPPI-IBVS with the project's default parameters (MppiParams{}) servoing a
// free-flying camera on the paper's task #113: the camera starts at oMc =
// (0.44, -0.23, -1.35) m, theta-u (10.95, -20.48, -50.15) deg, and should
// reach Pc1*, 0.75 m in front of the four points. Each period the camera
// measures the points, the controller returns the twist v_c (camera frame,
// m/s and rad/s), and the camera moves by it for dt. There is no robot here,
// so the joint-limit term of the default profile is left off. Prints one
// line per half second and exits 1 if the image error has not fallen to a
// tenth of its start within 8 s.
#include <cmath>
#include <cstdio>

#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/model/scene.hpp"

using namespace mppi_vs;

namespace {

// The frame the camera measures at oMc (float, as on the board).
FeatureFrame<float> measure(const Pose<double>& oMc, const CameraIntrinsics<double>& cam) {
  FeatureFrame<float> f;
  f.cMo = oMc.inverse().cast<float>();
  for (std::size_t i = 0; i < kNumPoints; ++i) {
    const Vec3<double> cP = oMc.inverse().apply(paper_object_points<double>()[i]);
    f.cP[i] = cP.cast<float>();
    f.uv[i] = cam.project(cP).cast<float>();
  }
  return f;
}

double image_error_px(const FeatureFrame<float>& f, const VisualTarget<double>& target) {
  double e2 = 0.0;
  for (std::size_t i = 0; i < kNumPoints; ++i) e2 += (f.uv[i].cast<double>() - target.uv[i]).squaredNorm();
  return std::sqrt(e2);
}

// 85 KB of plans and costs: static storage, as on a board.
mppi::MppiController<mppi::IbvsModel, 2000, 175> controller;

}  // namespace

int main() {
  const auto cam = CameraIntrinsics<double>::paper();
  const VisualTarget<double> target = make_target(paper_desired_pose_1<double>(), paper_object_points<double>(), cam);
  VisualTarget<float> target_f;
  for (std::size_t i = 0; i < kNumPoints; ++i) {
    target_f.uv[i] = target.uv[i].cast<float>();
    target_f.cP[i] = target.cP[i].cast<float>();
  }
  target_f.cdMo = target.cdMo.cast<float>();

  const mppi::IbvsModel model = mppi::make_ibvs_model(target_f, cam.cast<float>());
  mppi::MppiParams params;        // the default profile
  params.set_bounds(0.2f, 0.7f);  // the gantry's twist saturation [m/s, rad/s]
  if (controller.configure(params, model, cam.cast<float>()) != Status::kOk) return 2;

  Pose<double> oMc = pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15);
  FeatureFrame<float> frame = measure(oMc, cam);
  if (controller.reset(frame) != Status::kOk) return 2;
  const double e0 = image_error_px(frame, target);
  const int steps = 400;  // 8 s at dt = 20 ms
  for (int k = 0; k < steps; ++k) {
    Vec6<float> v_c;
    const Status s = controller.step(frame, v_c);
    if (s != Status::kOk) {
      std::printf("step %d: status %d, zero twist\n", k, static_cast<int>(s));
      return 1;
    }
    if (k % 25 == 0)
      std::printf("t = %5.2f s  v = (%+.4f %+.4f %+.4f) m/s  w = (%+.4f %+.4f %+.4f) rad/s  |e| = %7.2f px\n", 0.02 * k,
                  static_cast<double>(v_c(0)), static_cast<double>(v_c(1)), static_cast<double>(v_c(2)),
                  static_cast<double>(v_c(3)), static_cast<double>(v_c(4)), static_cast<double>(v_c(5)),
                  image_error_px(frame, target));
    controller.observe_applied_twist(v_c);
    oMc = oMc * se3_exp<double>(v_c.cast<double>(), 0.02);
    frame = measure(oMc, cam);
  }
  const double e_end = image_error_px(frame, target);
  std::printf("image error %.2f px -> %.2f px after %d steps\n", e0, e_end, steps);
  return e_end < 0.1 * e0 ? 0 : 1;
}
