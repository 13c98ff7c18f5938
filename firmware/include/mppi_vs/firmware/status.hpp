// Status codes returned by every firmware entry point. Callers check them;
// on anything but kOk the command is the safe one (zero velocity).
#pragma once

#include <cstdint>

namespace mppi_vs {

enum class Status : std::uint8_t {
  kOk = 0,
  kNotInitialized,    ///< step() before reset()
  kInvalidParameter,  ///< parameters out of range (lambda <= 0, bounds, ...)
  kNonFiniteInput,    ///< NaN or infinity in the feature frame
  kInvalidDepth,      ///< a depth is not positive
  kFeatureLost,       ///< a point is not tracked (visibility mask)
  kSingular,          ///< the interaction matrix lost rank
  kNoValidSample,     ///< every MPPI rollout diverged (NaN or infinite cost)
  kTooManyWorkers,    ///< the executor has more workers than the controller was built for
};

/// A short, static name of a status, for logs.
inline const char* to_string(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kNotInitialized: return "not_initialized";
    case Status::kInvalidParameter: return "invalid_parameter";
    case Status::kNonFiniteInput: return "non_finite_input";
    case Status::kInvalidDepth: return "invalid_depth";
    case Status::kFeatureLost: return "feature_lost";
    case Status::kSingular: return "singular";
    case Status::kNoValidSample: return "no_valid_sample";
    case Status::kTooManyWorkers: return "too_many_workers";
  }
  return "unknown";
}

}  // namespace mppi_vs
