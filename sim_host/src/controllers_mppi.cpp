// The MPPI controllers: the size table's queries and the dispatch by scheme
// (the schemes' builds are in controllers_mppi_{ibvs,3dvs,pbvs}.cpp).
#include "controllers_mppi.hpp"

namespace mppi_vs::sim {

namespace detail {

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
  p.lag_s = static_cast<float>(m.model_lag_s);
  p.accel_v = static_cast<float>(m.model_accel_v);
  p.accel_w = static_cast<float>(m.model_accel_w);
  p.seed = m.seed;
  return p;
}

void set_joint_term(const TaskSpec& spec, mppi::JointLimitTerm& joints) {
  joints.enabled = spec.mppi.joint_limit_term;
  joints.set_bounds(spec.robot.limits, spec.mppi.joint_margin);
}

}  // namespace detail

bool is_compiled_size(int K, int T) {
  for (const MppiSize& s : kMppiSizes)
    if (s.K == K && s.T == T) return true;
  return false;
}

std::string unsupported_size_message(int K, int T) {
  std::string m =
      "no compiled MPPI configuration K=" + std::to_string(K) + " T=" + std::to_string(T) + "; compiled (K x T):";
  for (const MppiSize& s : kMppiSizes) m += " " + std::to_string(s.K) + "x" + std::to_string(s.T);
  return m;
}

std::unique_ptr<HostController> make_mppi_controller(const TaskSpec& spec, const VisualTarget<float>& target,
                                                     const CameraIntrinsics<float>& cam_hat, std::string* error) {
  if (spec.mppi.threads < 1 || spec.mppi.threads > detail::kMaxThreads) {
    if (error) *error = "--threads must be in 1.." + std::to_string(detail::kMaxThreads);
    return nullptr;
  }
  switch (spec.scheme) {
    case Scheme::kMppiIbvs: return detail::make_mppi_ibvs(spec, target, cam_hat, error);
    case Scheme::kMppi3dvs: return detail::make_mppi_3dvs(spec, target, cam_hat, error);
    case Scheme::kMppiPbvs: return detail::make_mppi_pbvs(spec, target, cam_hat, error);
    case Scheme::kClassicalIbvs:
    case Scheme::kClassical3dvs:
    case Scheme::kClassicalPbvs: break;
  }
  if (error) *error = "not an MPPI scheme";
  return nullptr;
}

}  // namespace mppi_vs::sim
