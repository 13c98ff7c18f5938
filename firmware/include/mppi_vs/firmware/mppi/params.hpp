// Parameters of the MPPI core (Section III-A; defaults of Table I).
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

struct MppiParams {
  float lambda = 100.0f;  ///< inverse temperature
  float nu = 1000.0f;     ///< exploration variance, only in the control cost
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
  bool keep_nominal_sample = false;  ///< sample 0 uses du = 0
  /// Antithetic pairs: sample 2i+1 uses -du of sample 2i. The estimate of
  /// eq. 13 stays unbiased, and the even part of the cost (the squared drift
  /// of the noise, which says nothing about the gradient) no longer decides
  /// the weights inside a pair. With keep_nominal_sample, samples 0 and 1
  /// are both noise-free.
  bool antithetic = false;
  Smoothing smoothing = Smoothing::kSavitzkyGolay9;  ///< of the sequence after each update (smoothing.hpp)
  std::uint64_t seed = 1;

  /// Symmetric bounds |v_i| <= v_max, |w_i| <= w_max.
  void set_bounds(float v_max, float w_max) {
    for (int i = 0; i < 6; ++i) {
      u_max(i) = i < 3 ? v_max : w_max;
      u_min(i) = -u_max(i);
    }
  }
};

/// How the paper's Sigma_u numbers (Table I) become sigma2 and cost_sigma2.
/// The paper is ambiguous; kStdDevAndCost is the default because it is the
/// only reading under which the paper's lambdas reproduce its convergence
/// (measured in issue 3's notes; README "MPPI" section).
enum class SigmaReading : std::uint8_t {
  kVariance = 0,       ///< sigma2 = cost_sigma2 = s (shared/reference/paper-protocol.md's reading)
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
  return Status::kOk;
}

}  // namespace mppi_vs::mppi
