// The MPPI controllers for every compiled (K, T): one template, instantiated
// for the configurations of the paper's tests and the embedded one.
#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/platform/host/thread_pool.hpp"
#include "mppi_vs/sim/controllers.hpp"

namespace mppi_vs::sim {

namespace {

constexpr int kMaxThreads = 4;

template <class Model, int K, int T>
struct MppiHostController final : HostController {
  mppi::MppiController<Model, K, T, kMaxThreads> law;
  platform::ThreadPool pool;
  explicit MppiHostController(int threads) : pool(threads) {}
  Status reset(const FeatureFrame<float>& f) override { return law.reset(f); }
  Status step(const FeatureFrame<float>& f, Vec6<float>& v, const Deadline& d) override {
    return law.step(f, v, pool, d);
  }
  void observe_applied_twist(const Vec6<float>& v) override { law.observe_applied_twist(v); }
  Status observe_joints(const afma6::Joints<double>& q) override { return law.observe_joints(q); }
  double effective_samples() const override { return static_cast<double>(law.core().stats().effective_samples); }
};

mppi::MppiParams mppi_params(const TaskSpec& spec) {
  const MppiSpec& m = spec.mppi;
  mppi::MppiParams p;
  p.lambda = static_cast<float>(effective_lambda(spec));
  mppi::set_sigma_u(p, m.sigma_u.cast<float>(), m.sigma_reading);
  p.set_bounds(static_cast<float>(m.v_max), static_cast<float>(m.w_max));
  p.dt = static_cast<float>(spec.dt);
  p.weighting = m.weighting;
  p.keep_nominal_sample = m.keep_nominal_sample;
  p.smoothing = m.smoothing;
  p.antithetic = m.antithetic;
  p.ess_fraction = static_cast<float>(m.ess_fraction);
  p.lambda_min = static_cast<float>(m.lambda_min);
  p.lambda_max = static_cast<float>(m.lambda_max);
  p.ancillary_fraction = static_cast<float>(m.ancillary_fraction);
  p.brake_fraction = static_cast<float>(m.brake_fraction);
  p.seed = m.seed;
  return p;
}

template <class Model, int K, int T>
std::unique_ptr<HostController> build(const TaskSpec& spec, const Model& model, const CameraIntrinsics<float>& cam_hat,
                                      std::string* error) {
  auto c = std::make_unique<MppiHostController<Model, K, T>>(spec.mppi.threads);
  if (c->law.configure(mppi_params(spec), model, cam_hat) != Status::kOk) {
    if (error) *error = "invalid MPPI parameters";
    return nullptr;
  }
  return c;
}

// The joint-limit term of every scheme (--[no-]joint-limit-term, --joint-margin).
void set_joint_term(const TaskSpec& spec, mppi::JointLimitTerm& joints) {
  joints.enabled = spec.mppi.joint_limit_term;
  joints.set_bounds(spec.robot.limits, spec.mppi.joint_margin);
}

template <class Model>
std::unique_ptr<HostController> build_for_size(const TaskSpec& spec, const Model& model,
                                               const CameraIntrinsics<float>& cam_hat, std::string* error) {
  const int K = spec.mppi.samples, T = spec.mppi.horizon;
  if (K == 2000 && T == 175) return build<Model, 2000, 175>(spec, model, cam_hat, error);
  if (K == 1000 && T == 250) return build<Model, 1000, 250>(spec, model, cam_hat, error);
  if (K == 2000 && T == 50) return build<Model, 2000, 50>(spec, model, cam_hat, error);
  if (K == 100 && T == 175) return build<Model, 100, 175>(spec, model, cam_hat, error);
  if (K == 128 && T == 64) return build<Model, 128, 64>(spec, model, cam_hat, error);
  if (K == 64 && T == 64) return build<Model, 64, 64>(spec, model, cam_hat, error);  // the embedded configuration
  if (K == 64 && T == 56) return build<Model, 64, 56>(spec, model, cam_hat, error);  // the board's (default profile)
  if (K == 32 && T == 20) return build<Model, 32, 20>(spec, model, cam_hat, error);
  if (error) {
    *error = "no compiled MPPI configuration K=" + std::to_string(K) + " T=" + std::to_string(T) + "; compiled:";
    for (const auto& kt : compiled_mppi_configs())
      *error += " " + std::to_string(kt.first) + "x" + std::to_string(kt.second);
  }
  return nullptr;
}

}  // namespace

const std::vector<std::pair<int, int>>& compiled_mppi_configs() {
  static const std::vector<std::pair<int, int>> configs = {{2000, 175}, {1000, 250}, {2000, 50}, {100, 175},
                                                           {128, 64},   {64, 64},    {64, 56},   {32, 20}};
  return configs;
}

std::unique_ptr<HostController> make_mppi_controller(const TaskSpec& spec, const VisualTarget<float>& target,
                                                     const CameraIntrinsics<float>& cam_hat, std::string* error) {
  if (spec.mppi.threads < 1 || spec.mppi.threads > kMaxThreads) {
    if (error) *error = "--threads must be in 1.." + std::to_string(kMaxThreads);
    return nullptr;
  }
  switch (spec.scheme) {
    case Scheme::kMppiIbvs: {
      mppi::IbvsModel m;
      m.l_case = spec.l_case;
      m.cam_hat = cam_hat;
      m.z_max = static_cast<float>(spec.mppi.z_max);
      set_joint_term(spec, m.joints);
      m.ancillary.gain = static_cast<float>(spec.mppi.ancillary_gain);
      m.set_target(target);
      return build_for_size(spec, m, cam_hat, error);
    }
    case Scheme::kMppi3dvs: {
      mppi::Dvs3dModel m;
      set_joint_term(spec, m.joints);
      m.image.enabled = spec.mppi.image_term;
      m.image.cam = cam_hat;
      m.ancillary.gain = static_cast<float>(spec.mppi.ancillary_gain);
      m.set_target(target);
      return build_for_size(spec, m, cam_hat, error);
    }
    default: break;
  }
  switch (spec.mppi.visibility) {
    case mppi::PbvsVisibility::kEq17: {
      mppi::PbvsModel<mppi::PbvsVisibility::kEq17> m;
      set_joint_term(spec, m.joints);
      m.ancillary.gain = static_cast<float>(spec.mppi.ancillary_gain);
      m.set_target(target, cam_hat);
      return build_for_size(spec, m, cam_hat, error);
    }
    case mppi::PbvsVisibility::kEq18: {
      mppi::PbvsModel<mppi::PbvsVisibility::kEq18> m;
      set_joint_term(spec, m.joints);
      m.image.enabled = spec.mppi.image_term;
      m.ancillary.gain = static_cast<float>(spec.mppi.ancillary_gain);
      m.set_target(target, cam_hat);
      return build_for_size(spec, m, cam_hat, error);
    }
    default: {
      mppi::PbvsModel<mppi::PbvsVisibility::kNone> m;
      set_joint_term(spec, m.joints);
      m.ancillary.gain = static_cast<float>(spec.mppi.ancillary_gain);
      m.set_target(target, cam_hat);
      return build_for_size(spec, m, cam_hat, error);
    }
  }
}

}  // namespace mppi_vs::sim
