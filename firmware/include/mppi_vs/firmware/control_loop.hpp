// The control loop that ships on the board: once per period, read a frame
// from the feature sensor, run the controller, send the twist to the
// actuator. Pure glue over ports given as template parameters (see
// platform/include/mppi_vs/platform/ports.hpp), so it never sees a driver.
#pragma once

#include <cstdint>

#include "mppi_vs/firmware/feature_frame.hpp"

namespace mppi_vs {

template <class T>
struct LoopTick {
  Status status = Status::kNotInitialized;
  Vec6<T> command = Vec6<T>::Zero();  ///< twist sent to the actuator
  std::uint64_t compute_ns = 0;       ///< time spent in the controller [ns]
};

template <class T, class Controller, class Clock, class Sensor, class Actuator>
class ControlLoop {
 public:
  ControlLoop(Controller& controller, Clock& clock, Sensor& sensor, Actuator& actuator)
      : controller_(controller), clock_(clock), sensor_(sensor), actuator_(actuator) {}

  /// One period. On any failure the actuator receives zero velocity.
  LoopTick<T> tick() {
    LoopTick<T> out;
    if (started_) controller_.observe_applied_twist(actuator_.applied());
    FeatureFrame<T> frame;
    if (!sensor_.read(frame)) {
      out.status = Status::kFeatureLost;
    } else {
      const std::uint64_t t0 = clock_.now_ns();
      out.status = started_ ? controller_.step(frame, out.command) : controller_.reset(frame);
      if (!started_ && out.status == Status::kOk) {
        started_ = true;
        out.status = controller_.step(frame, out.command);
      }
      out.compute_ns = clock_.now_ns() - t0;
    }
    if (out.status != Status::kOk) out.command.setZero();
    actuator_.send(out.command);
    return out;
  }

 private:
  Controller& controller_;
  Clock& clock_;
  Sensor& sensor_;
  Actuator& actuator_;
  bool started_ = false;
};

}  // namespace mppi_vs
