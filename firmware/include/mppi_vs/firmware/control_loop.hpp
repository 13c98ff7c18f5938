// The control loop that ships on the board: once per period, read a frame
// from the feature sensor (and, for a controller that uses them, the joints
// from the encoders), run the controller, send the twist to the actuator. Pure glue over ports given as template
// parameters (see platform/include/mppi_vs/platform/ports.hpp), so it never sees a driver.
#pragma once

#include <cstdint>
#include <type_traits>

#include "mppi_vs/firmware/deadline.hpp"
#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/firmware/frame_guard.hpp"
#include "mppi_vs/firmware/frame_predictor.hpp"

namespace mppi_vs {

template <class T>
struct LoopTick {
  Status status = Status::kNotInitialized;
  Vec6<T> command = Vec6<T>::Zero();  ///< twist sent to the actuator
  std::uint64_t compute_ns = 0;       ///< time spent in the controller [ns]
  /// Why this period's frame was not used (kNoFrame, kFrameTooOld, ...; the
  /// guard's verdict, or the controller's); kOk: it was. A controller that
  /// bridges frames may servo without one (status kOk), on its prediction.
  Status frame_status = Status::kNoFrame;
  /// A controller that bridges frames: what its state was made of.
  PredictionReport prediction;
};

/// True for a controller that declares kBridgesFrames = true: it takes
/// step(frame, now_ns, v, deadline) for a frame that passed the guard (late,
/// hidden points) and bridge(why, v, deadline) for a period without one.
template <class C, class = void>
struct ControllerBridgesFrames : std::false_type {};
template <class C>
struct ControllerBridgesFrames<C, std::enable_if_t<C::kBridgesFrames>> : std::true_type {};

struct LoopConfig {
  /// Compute budget of a control step from the start of tick(); 0: none [ns].
  std::uint64_t budget_ns = 0;
  /// Consecutive overruns served by the fallback before the loop commands
  /// zero velocity instead (the fallback is an open-loop replay of the plan).
  int max_fallback_periods = 5;
  FrameGuardConfig guard;
};

/// The default joint port: the loop reads no joints (a controller that does
/// not use them).
struct NoJointEncoder {};

/// Encoder: a JointEncoder port (ports.hpp) whose reading goes to the
/// controller's observe_joints(q) before its step, or NoJointEncoder.
template <class T, class Controller, class Clock, class Sensor, class Actuator, class Encoder = NoJointEncoder>
class ControlLoop {
 public:
  ControlLoop(Controller& controller, Clock& clock, Sensor& sensor, Actuator& actuator, const LoopConfig& config = {})
      : controller_(controller),
        clock_(clock),
        sensor_(sensor),
        actuator_(actuator),
        config_(config),
        guard_(config.guard) {
    static_assert(std::is_same_v<Encoder, NoJointEncoder>, "a loop with a JointEncoder takes it in its constructor");
  }
  ControlLoop(Controller& controller, Clock& clock, Sensor& sensor, Actuator& actuator, Encoder& encoder,
              const LoopConfig& config = {})
      : ControlLoop(controller, clock, sensor, actuator, config, &encoder) {}

  /// One period. The actuator receives zero velocity on any failure, and on
  /// kDeadlineOverrun the controller's fallback (an MPPI controller: the plan
  /// it made last period for this one) for at most max_fallback_periods in a
  /// row. A controller that bridges frames (ControllerBridgesFrames) gets the
  /// periods without a usable frame too, and servos on its prediction within
  /// its bounds; any other controller gets only frames that passed the guard.
  /// The controller recovers by itself when good frames return; after
  /// kInvalidDepth from a step (its depth estimate became unusable) the loop
  /// restarts it with reset() on the next good frame. A period without a
  /// good joint reading (kNoJointReading, or the controller's status for it)
  /// drops its frame and commands zero. A command that is not finite is
  /// never sent: zero instead, with kNonFiniteInput.
  LoopTick<T> tick() {
    LoopTick<T> out;
    const std::uint64_t t0 = clock_.now_ns();
    if (started_) controller_.observe_applied_twist(actuator_.applied());
    const Status joints = read_joints();
    FeatureFrame<T> frame;
    const Status frame_status = sensor_.read(frame) ? guard_.check(frame, t0) : Status::kNoFrame;
    out.frame_status = frame_status;
    if (joints != Status::kOk) {
      out.status = joints;
    } else if (frame_status != Status::kOk && (!started_ || !ControllerBridgesFrames<Controller>::value)) {
      out.status = frame_status;
    } else {
      out.status = run(frame_status, frame, t0, out);
      // The frame passed the guard, so the controller's own depth estimate failed: restart it.
      if (started_ && out.status == Status::kInvalidDepth) started_ = false;
      out.compute_ns = clock_.now_ns() - t0;
    }
    // Saturates one past the limit: no overflow however long the overruns last.
    if (out.status != Status::kDeadlineOverrun)
      overruns_ = 0;
    else if (overruns_ <= config_.max_fallback_periods)
      ++overruns_;
    const bool fallback_ok = out.status == Status::kDeadlineOverrun && overruns_ <= config_.max_fallback_periods;
    if (out.status != Status::kOk && !fallback_ok) out.command.setZero();
    if (!all_finite(out.command)) {
      out.command.setZero();
      out.status = Status::kNonFiniteInput;
    }
    actuator_.send(out.command);
    return out;
  }

 private:
  ControlLoop(Controller& controller, Clock& clock, Sensor& sensor, Actuator& actuator, const LoopConfig& config,
              Encoder* encoder)
      : controller_(controller),
        clock_(clock),
        sensor_(sensor),
        actuator_(actuator),
        encoder_(encoder),
        config_(config),
        guard_(config.guard) {}

  // The controller on this period: reset first if it has not started
  // (frame_status is then kOk), then a step on the frame that passed the
  // guard, or a bridge for a period without one.
  Status run(Status frame_status, const FeatureFrame<T>& frame, std::uint64_t t0, LoopTick<T>& out) {
    const ClockDeadline<Clock> at{&clock_, t0 + config_.budget_ns};
    const Deadline deadline = config_.budget_ns > 0 ? at.deadline() : Deadline::none();
    if (!started_) {
      const Status s = controller_.reset(frame);
      if (s != Status::kOk) return s;
      started_ = true;
    }
    if constexpr (ControllerBridgesFrames<Controller>::value) {
      const Status s = frame_status == Status::kOk ? controller_.step(frame, t0, out.command, deadline)
                                                   : controller_.bridge(frame_status, out.command, deadline);
      out.prediction = controller_.prediction();
      if (out.prediction.frame != Status::kOk) out.frame_status = out.prediction.frame;
      return s;
    } else {
      return controller_.step(frame, out.command, deadline);
    }
  }

  Status read_joints() {
    if constexpr (std::is_same_v<Encoder, NoJointEncoder>) {
      return Status::kOk;
    } else {
      Vec6<double> q;
      if (!encoder_->read(q)) return Status::kNoJointReading;
      return controller_.observe_joints(q);
    }
  }

  Controller& controller_;
  Clock& clock_;
  Sensor& sensor_;
  Actuator& actuator_;
  Encoder* encoder_ = nullptr;
  LoopConfig config_;
  FrameGuard guard_;
  bool started_ = false;
  int overruns_ = 0;
};

}  // namespace mppi_vs
