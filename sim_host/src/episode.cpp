#include "mppi_vs/sim/episode.hpp"

#include <cmath>
#include <memory>

#include "mppi_vs/firmware/control_loop.hpp"
#include "mppi_vs/platform/host/host_clock.hpp"
#include "mppi_vs/platform/ports.hpp"

namespace mppi_vs::sim {

std::optional<Scheme> parse_scheme(const std::string& name) {
  if (name == "c-ibvs") return Scheme::kClassicalIbvs;
  if (name == "c-3dvs") return Scheme::kClassical3dvs;
  if (name == "c-pbvs") return Scheme::kClassicalPbvs;
  return std::nullopt;
}

const char* scheme_name(Scheme s) {
  switch (s) {
    case Scheme::kClassicalIbvs: return "c-ibvs";
    case Scheme::kClassical3dvs: return "c-3dvs";
    case Scheme::kClassicalPbvs: return "c-pbvs";
  }
  return "?";
}

double convergence_threshold(Scheme s) { return s == Scheme::kClassicalIbvs ? 0.6 : 0.003; }

namespace {

// The firmware controllers behind one host-side interface.
struct HostController {
  virtual ~HostController() = default;
  virtual Status reset(const FeatureFrame<float>& f) = 0;
  virtual Status step(const FeatureFrame<float>& f, Vec6<float>& v) = 0;
  virtual void observe_applied_twist(const Vec6<float>& v) = 0;
};

template <class Law>
struct LawController final : HostController {
  Law law;
  Status reset(const FeatureFrame<float>& f) override { return law.reset(f); }
  Status step(const FeatureFrame<float>& f, Vec6<float>& v) override { return law.step(f, v); }
  void observe_applied_twist(const Vec6<float>& v) override { law.observe_applied_twist(v); }
};

template <class Law>
std::unique_ptr<HostController> make_law(const ClassicalParams<float>& p, const VisualTarget<float>& target) {
  auto c = std::make_unique<LawController<Law>>();
  if (c->law.configure(p, target) != Status::kOk) return nullptr;
  return c;
}

std::unique_ptr<HostController> make_controller(const TaskSpec& spec, const CameraIntrinsics<double>& cam,
                                                const VisualTarget<float>& target) {
  ClassicalParams<float> p;
  p.lambda = static_cast<float>(spec.lambda);
  p.dt = static_cast<float>(spec.dt);
  p.l_case = spec.l_case;
  const CalibrationError& e = spec.calibration;
  p.cam_hat = cam.with_errors(e.df, e.drho_u, e.drho_v, e.du0, e.dv0).cast<float>();
  switch (spec.scheme) {
    case Scheme::kClassicalIbvs: return make_law<ClassicalIbvs<float>>(p, target);
    case Scheme::kClassical3dvs: return make_law<Classical3dvs<float>>(p, target);
    case Scheme::kClassicalPbvs: return make_law<ClassicalPbvs<float>>(p, target);
  }
  return nullptr;
}

// The convergence metric on the true (noise-free) view.
double feature_error(Scheme s, const CameraView& view, const VisualTarget<double>& target) {
  double sq = 0.0;
  if (s == Scheme::kClassicalPbvs) return (target.cdMo * view.cMo.inverse()).t.norm();
  for (int i = 0; i < kNumPoints; ++i)
    sq += s == Scheme::kClassicalIbvs ? (view.uv[i] - target.uv[i]).squaredNorm()
                                      : (view.cP[i] - target.cP[i]).squaredNorm();
  return std::sqrt(sq);
}

// R_LM test on e = oPc - oPc*: MSE1 = (2/6)|e_t|^2 < 1e-5, MSE2 = (2/6)|e_r|^2 < 1e-4.
void score_final_pose(const Pose<double>& oMc, const Pose<double>& oMcd, EpisodeResult& r) {
  const Vec3<double> e_t = oMc.t - oMcd.t;
  const Vec3<double> e_r = thetau_from_rotation(oMc.R) - thetau_from_rotation(oMcd.R);
  r.final_translation_error_m = e_t.norm();
  r.final_rotation_error_deg = rad2deg(thetau_from_rotation<double>(oMcd.R.transpose() * oMc.R).norm());
  const bool at_goal = (2.0 / 6.0) * e_t.squaredNorm() < 1e-5 && (2.0 / 6.0) * e_r.squaredNorm() < 1e-4;
  r.r_lm = !r.p_out && !r.r_jl && !at_goal;
  r.success = !r.r_lm && !r.p_out && !r.r_jl;
}

}  // namespace

std::optional<EpisodeResult> run_episode(const TaskSpec& spec, std::vector<TrajectorySample>* trajectory,
                                         std::string* error) {
  RobotSim robot(spec.robot);
  if (!robot.set_camera_pose(spec.oMc_init)) {
    if (error) *error = "initial pose is outside the Afma6 joint limits";
    return std::nullopt;
  }
  const auto cam = CameraIntrinsics<double>::paper();
  CameraSim camera(cam, paper_object_points<double>(), spec.noise, spec.seed);
  if (!camera.view(robot.camera_pose()).all_visible) {
    if (error) *error = "a point is outside the image at the initial pose";
    return std::nullopt;
  }
  const VisualTarget<double> target = make_target(spec.oMc_desired, camera.object_points(), cam);
  VisualTarget<float> target_f;
  for (int i = 0; i < kNumPoints; ++i) {
    target_f.uv[i] = target.uv[i].cast<float>();
    target_f.cP[i] = target.cP[i].cast<float>();
  }
  target_f.cdMo = target.cdMo.cast<float>();
  auto controller = make_controller(spec, cam, target_f);
  if (!controller) {
    if (error) *error = "invalid controller parameters";
    return std::nullopt;
  }
  platform::HostClock clock;
  platform::MailboxFeatureSensor<float> sensor;
  platform::LatchVelocityActuator<float> actuator;
  ControlLoop<float, HostController, platform::HostClock, platform::MailboxFeatureSensor<float>,
              platform::LatchVelocityActuator<float>>
      loop(*controller, clock, sensor, actuator);

  EpisodeResult r;
  const int n_steps = static_cast<int>(std::lround(spec.duration_s / spec.dt));
  const double threshold = convergence_threshold(spec.scheme);
  for (int k = 0; k < n_steps; ++k) {
    const Pose<double> oMc = robot.camera_pose();
    const CameraView view = camera.view(oMc);
    if (!view.all_visible) {  // the robot stops at once
      r.p_out = true;
      break;
    }
    r.final_feature_error = feature_error(spec.scheme, view, target);
    if (!r.converged && r.final_feature_error < threshold) {
      r.converged = true;
      r.convergence_time_s = k * spec.dt;
    }
    sensor.post(camera.measure(view, static_cast<std::uint32_t>(k)));
    const LoopTick<float> tick = loop.tick();
    const Vec6<double> v_c = tick.command.cast<double>();
    const RobotStepReport rep = robot.step(v_c, spec.dt);
    actuator.report_applied(robot.applied_camera_twist().cast<float>());
    r.r_jl = r.r_jl || rep.joint_limit_stop;
    ++r.steps;
    if (trajectory)
      trajectory->push_back(TrajectorySample{k * spec.dt, robot.joints(), v_c, oMc, view.uv, r.final_feature_error,
                                             tick.status, rep.joint_limit_stop});
  }
  score_final_pose(robot.camera_pose(), spec.oMc_desired, r);
  return r;
}

}  // namespace mppi_vs::sim
