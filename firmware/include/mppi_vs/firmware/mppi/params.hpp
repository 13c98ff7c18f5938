// Parameters of the MPPI core (Section III-A). The defaults are the
// project's recommendation, Table I plus the mechanisms below that go beyond
// the paper (antithetic pairs, the noise-free samples, the adaptive
// temperature, the ancillary proposal); paper_params() is Table I as printed.
#pragma once

#include <cstdint>
#include <limits>

#include "mppi_vs/firmware/mppi/smoothing.hpp"
#include "mppi_vs/firmware/status.hpp"
#include "mppi_vs/model/math.hpp"
#include "mppi_vs/model/types.hpp"

namespace mppi_vs::mppi {

/// Which cost weights a sample's perturbation at time t.
enum class Weighting : std::uint8_t {
  kWholeTrajectory = 0,  ///< S_k over the whole horizon (the author's code; default)
  kCostToGo = 1,         ///< S_{t,k} from t onward (the paper's eq. 13 read literally)
};

/// Table I's temperatures, the one place they are written: each model names
/// its own as kPaperLambda. In units of its cost (IBVS: px^2, 3DVS and PBVS:
/// m^2 and rad^2); double so that a host report prints them as written, and
/// exactly 100.0f, 1e-2f, 1e-3f once rounded to float.
inline constexpr double kPaperLambdaIbvs = 100.0;
inline constexpr double kPaperLambda3dvs = 1e-2;
inline constexpr double kPaperLambdaPbvs = 1e-3;

struct MppiParams {
  /// The temperature lambda: of the weights exp(-S / lambda) unless
  /// ess_fraction adapts them, and always the scale of the control cost's
  /// R = lambda/2 inv(Sigma).
  float lambda = static_cast<float>(kPaperLambdaIbvs);
  float nu = 1000.0f;  ///< exploration variance, only in the control cost
  /// Variance of du. Default: the paper's Table I numbers read as standard
  /// deviations (0.02 m/s, 0.01 m/s, ...), squared; see sigma_u_reading() below.
  Vec6<float> sigma2 = (Vec6<float>() << 4e-4f, 1e-4f, 1e-4f, 4e-4f, 4e-4f, 1e-4f).finished();
  /// The Sigma of the control cost's R = lambda/2 inv(Sigma); zero means
  /// sigma2. Default: Table I's numbers as they are, which is what code that
  /// samples du = sigma * N(0,1) and builds R = lambda/2 / sigma computes.
  Vec6<float> cost_sigma2 = (Vec6<float>() << 0.02f, 0.01f, 0.01f, 0.02f, 0.02f, 0.01f).finished();
  Vec6<float> u_min = Vec6<float>::Constant(-std::numeric_limits<float>::infinity());  ///< g(v) bounds [m/s, rad/s]
  Vec6<float> u_max = Vec6<float>::Constant(std::numeric_limits<float>::infinity());
  float dt = 0.02f;  ///< control period and rollout step [s]
  Weighting weighting = Weighting::kWholeTrajectory;
  bool keep_nominal_sample = true;  ///< the first sample of each group uses du = 0 (beyond the paper)
  /// Antithetic pairs: sample 2i+1 uses -du of sample 2i. The estimate of
  /// eq. 13 stays unbiased, and the even part of the cost (the squared drift
  /// of the noise, which says nothing about the gradient) no longer decides
  /// the weights inside a pair. With keep_nominal_sample, samples 0 and 1
  /// are both noise-free.
  bool antithetic = true;                            ///< beyond the paper
  Smoothing smoothing = Smoothing::kSavitzkyGolay9;  ///< of the sequence after each update (smoothing.hpp)
  std::uint64_t seed = 1;
  /// Adaptive temperature (temperature.hpp), beyond the paper: 0 keeps the
  /// weights at lambda; gamma in (0, 1] chooses, each step, the weights'
  /// temperature in [lambda_min, lambda_max] at which the effective sample
  /// size is gamma K. Whole-trajectory weighting only.
  float ess_fraction = 0.1f;
  float lambda_min = 1e-6f, lambda_max = 1e9f;
  /// Proposal groups (proposals.hpp), beyond the paper: the share of the K
  /// samples drawn around the model's ancillary (classical-law) sequence and
  /// around the zero sequence (brake), each rounded to whole blocks; the rest
  /// is drawn around the previous plan. Both 0: the paper's sampler.
  float ancillary_fraction = 0.25f;
  float brake_fraction = 0.0f;
  /// The robot's response in the rollouts, beyond the paper: the executed
  /// twist follows each sample's command with a first-order lag of time
  /// constant lag_s [s], range [0, 1] (0: at once, the paper's model), its
  /// change per step bounded by accel_v [m/s^2] and accel_w [rad/s^2]
  /// (> 0; infinity: no bound). The rollouts start from the executed twist
  /// the robot reported (observe_applied_twist).
  float lag_s = 0.0f;
  float accel_v = std::numeric_limits<float>::infinity();
  float accel_w = std::numeric_limits<float>::infinity();

  /// True when the rollouts model the robot's response (lag or acceleration bound).
  bool models_response() const {
    return lag_s > 0.0f || accel_v < std::numeric_limits<float>::infinity() ||
           accel_w < std::numeric_limits<float>::infinity();
  }

  /// Symmetric bounds |v_i| <= v_max, |w_i| <= w_max.
  void set_bounds(float v_max, float w_max) {
    for (int i = 0; i < 6; ++i) {
      u_max(i) = i < 3 ? v_max : w_max;
      u_min(i) = -u_max(i);
    }
  }
};

/// Table I as printed (the paper's sampler: one group around the plan, i.i.d.
/// noise, a fixed temperature), with the defaults' Sigma_u reading.
inline MppiParams paper_params() {
  MppiParams p;
  p.keep_nominal_sample = false;
  p.antithetic = false;
  p.ess_fraction = 0.0f;
  p.ancillary_fraction = 0.0f;
  p.brake_fraction = 0.0f;
  return p;
}

/// How the paper's Sigma_u numbers (Table I) become sigma2 and cost_sigma2.
/// The paper is ambiguous; kStdDevAndCost is the default because it is the
/// only reading under which the paper's lambdas reproduce its convergence
/// (measured in results/paper-profile.md; docs/mppi.md).
enum class SigmaReading : std::uint8_t {
  kVariance = 0,       ///< sigma2 = cost_sigma2 = s (docs/protocol.md's reading)
  kStdDev = 1,         ///< sigma2 = cost_sigma2 = s^2
  kStdDevAndCost = 2,  ///< sigma2 = s^2, cost_sigma2 = s
};

/// Sets sigma2 and cost_sigma2 from the paper's numbers s (all > 0).
inline void set_sigma_u(MppiParams& p, const Vec6<float>& s, SigmaReading reading) {
  const Vec6<float> s2 = s.cwiseProduct(s);
  p.sigma2 = reading == SigmaReading::kVariance ? s : s2;
  p.cost_sigma2 = reading == SigmaReading::kStdDevAndCost ? s : p.sigma2;
}

/// The Sigma of R: cost_sigma2 where set, else sigma2.
inline float control_cost_variance(const MppiParams& p, int i) {
  return p.cost_sigma2(i) > 0.0f ? p.cost_sigma2(i) : p.sigma2(i);
}

/// Checks the parameters; each kind of error has its own status.
inline Status validate(const MppiParams& p) {
  if (!(p.lambda > 0.0f) || !dmath::is_finite(p.lambda)) return Status::kInvalidTemperature;
  for (int i = 0; i < 6; ++i) {
    if (!(p.sigma2(i) > 0.0f) || !(p.sigma2(i) <= 1e4f)) return Status::kInvalidVariance;  // sigma <= 100
    if (!(p.cost_sigma2(i) >= 0.0f) || !(p.cost_sigma2(i) <= 1e4f)) return Status::kInvalidVariance;
    if (!(p.u_min(i) <= 0.0f) || !(p.u_max(i) >= 0.0f)) return Status::kInvalidBounds;  // NaN fails too
  }
  if (!(p.nu >= 1.0f) || !dmath::is_finite(p.nu)) return Status::kInvalidParameter;
  if (!(p.dt > 0.0f) || !dmath::is_finite(p.dt)) return Status::kInvalidParameter;
  if (p.smoothing != Smoothing::kNone && p.smoothing != Smoothing::kSavitzkyGolay9) return Status::kInvalidParameter;
  if (p.weighting != Weighting::kWholeTrajectory && p.weighting != Weighting::kCostToGo)
    return Status::kInvalidParameter;
  const bool adaptive = p.ess_fraction != 0.0f;
  if (!(p.ess_fraction >= 0.0f && p.ess_fraction <= 1.0f)) return Status::kInvalidTemperature;
  if (adaptive && !(p.lambda_min > 0.0f && p.lambda_max >= p.lambda_min && dmath::is_finite(p.lambda_max)))
    return Status::kInvalidTemperature;
  const float groups = p.ancillary_fraction + p.brake_fraction;
  if (!(p.ancillary_fraction >= 0.0f) || !(p.brake_fraction >= 0.0f) || !(groups < 1.0f))
    return Status::kInvalidParameter;
  // The per-step weights of cost-to-go have no single temperature or mixture correction.
  if ((adaptive || groups > 0.0f) && p.weighting == Weighting::kCostToGo) return Status::kInvalidParameter;
  if (!(p.lag_s >= 0.0f && p.lag_s <= 1.0f) || !(p.accel_v > 0.0f) || !(p.accel_w > 0.0f))
    return Status::kInvalidParameter;  // NaN fails too
  return Status::kOk;
}

}  // namespace mppi_vs::mppi
