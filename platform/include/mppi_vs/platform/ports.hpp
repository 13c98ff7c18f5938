// The ports between the firmware control loop and the outside world. The
// loop (firmware/control_loop.hpp) takes them as template parameters, so a
// port is any type with these members; no virtual dispatch on the board.
//
//   Clock:            std::uint64_t now_ns();          monotonic time [ns]
//   FeatureSensor<T>: bool read(FeatureFrame<T>& f);   false if no frame
//   VelocityActuator<T>: void send(const Vec6<T>& v);  camera twist [m/s, rad/s]
//                        Vec6<T> applied();             twist executed over the
//                        last period (joint odometry; the last command if the
//                        robot gives no feedback)
//   JointEncoder (optional): bool read(Vec6<double>& q);  joints [m, rad],
//                        false if no reading this period
//
// Host implementations are in platform/host, board ones in platform/board.
#pragma once

#include "mppi_vs/firmware/feature_frame.hpp"

namespace mppi_vs::platform {

/// A one-slot mailbox: the producer (a tracker, or the simulator) posts the
/// latest frame; read() hands it over once.
template <class T>
class MailboxFeatureSensor {
 public:
  void post(const FeatureFrame<T>& f) {
    frame_ = f;
    full_ = true;
  }
  bool read(FeatureFrame<T>& f) {
    if (!full_) return false;
    f = frame_;
    full_ = false;
    return true;
  }

 private:
  FeatureFrame<T> frame_;
  bool full_ = false;
};

/// Keeps the last command for the consumer (a robot driver, or the simulator).
template <class T>
class LatchVelocityActuator {
 public:
  void send(const Vec6<T>& v) { last_ = applied_ = v; }
  /// The robot's report of what it executed (a stop, a saturation).
  void report_applied(const Vec6<T>& v) { applied_ = v; }
  const Vec6<T>& last() const { return last_; }
  Vec6<T> applied() const { return applied_; }

 private:
  Vec6<T> last_ = Vec6<T>::Zero();
  Vec6<T> applied_ = Vec6<T>::Zero();
};

/// A one-slot mailbox for the joint reading [m, rad] (posted by a robot
/// driver, or the simulator, each period): read() hands a reading over once,
/// so a driver that stops posting gives the loop no reading, not a stale one.
class MailboxJointEncoder {
 public:
  void post(const Vec6<double>& q) {
    q_ = q;
    has_reading_ = true;
  }
  bool read(Vec6<double>& q) {
    if (!has_reading_) return false;
    q = q_;
    has_reading_ = false;
    return true;
  }

 private:
  Vec6<double> q_ = Vec6<double>::Zero();
  bool has_reading_ = false;
};

}  // namespace mppi_vs::platform
