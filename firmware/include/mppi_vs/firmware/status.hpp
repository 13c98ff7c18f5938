// Status codes returned by every firmware entry point. Callers check them;
// on anything but kOk the command is the safe one (zero velocity), except
// kDeadlineOverrun, whose command is the documented fallback (control_loop.hpp).
#pragma once

#include <cstdint>

namespace mppi_vs {

enum class Status : std::uint8_t {
  kOk = 0,
  kNotInitialized,      ///< step() before reset()
  kInvalidParameter,    ///< parameters out of range (lambda <= 0, bounds, ...)
  kNonFiniteInput,      ///< NaN or infinity in an input: the frame, the joints, the state or a command
  kInvalidDepth,        ///< a depth is not positive
  kFeatureLost,         ///< a point is not tracked (visibility mask)
  kSingular,            ///< the interaction matrix lost rank
  kNoValidSample,       ///< every MPPI rollout diverged (NaN or infinite cost)
  kTooManyWorkers,      ///< the executor has more workers than the controller was built for
  kInvalidTemperature,  ///< MPPI lambda not finite and > 0
  kInvalidVariance,     ///< a sampling or control-cost variance not finite and > 0
  kInvalidBounds,       ///< control bounds not u_min <= 0 <= u_max (e.g. v_min > v_max), or NaN
  kPointOutOfImage,     ///< a point far outside the image: a tracker error, not a motion
  kStaleFrame,          ///< the frame's sequence number did not advance
  kFrameTooOld,         ///< the frame was captured longer ago than the age bound
  kBadTimestamp,        ///< the frame's capture time is in the future
  kNoFrame,             ///< the sensor had no frame this period
  kDeadlineOverrun,     ///< the step ran out of its compute budget; the command is the fallback
  kNoJointReading,      ///< the joint encoders gave no reading this period
  kJointOutOfRange,     ///< a joint reading far outside the robot's limits: an encoder error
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
    case Status::kInvalidTemperature: return "invalid_temperature";
    case Status::kInvalidVariance: return "invalid_variance";
    case Status::kInvalidBounds: return "invalid_bounds";
    case Status::kPointOutOfImage: return "point_out_of_image";
    case Status::kStaleFrame: return "stale_frame";
    case Status::kFrameTooOld: return "frame_too_old";
    case Status::kBadTimestamp: return "bad_timestamp";
    case Status::kNoFrame: return "no_frame";
    case Status::kDeadlineOverrun: return "deadline_overrun";
    case Status::kNoJointReading: return "no_joint_reading";
    case Status::kJointOutOfRange: return "joint_out_of_range";
  }
  return "unknown";
}

}  // namespace mppi_vs
