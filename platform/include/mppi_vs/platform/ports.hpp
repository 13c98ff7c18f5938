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

/// A one-slot mailbox: the producer posts the latest value; read() hands it
/// over once, so a producer that stops posting gives the reader nothing, not
/// a stale value.
template <class V>
class Mailbox {
 public:
  void post(const V& v) {
    value_ = v;
    full_ = true;
  }
  bool read(V& v) {
    if (!full_) return false;
    v = value_;
    full_ = false;
    return true;
  }

 private:
  V value_{};
  bool full_ = false;
};

/// The feature sensor: a tracker, or the simulator, posts each frame.
template <class T>
using MailboxFeatureSensor = Mailbox<FeatureFrame<T>>;
/// The joint encoder: a robot driver, or the simulator, posts the joints
/// [m, rad] each period.
using MailboxJointEncoder = Mailbox<Vec6<double>>;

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

}  // namespace mppi_vs::platform
