// The VelocityActuator port over the joint link (joint_link.hpp): each
// send() puts the period's camera twist on the line in a command frame with
// the next number, so the joint controller executes exactly the firmware's
// float bits and can tell a lost command by a gap in the numbers (what it
// does then, hold or stop, is its own watchdog's business).
//
// applied() is the last command sent, as ports.hpp allows for a robot
// without feedback; OdometryLinkActuator below takes the joint controller's
// odometry from the joint answers instead. report() sends the loop's status
// and compute time for the last command.
//
// Byte port: as LinkJointEncoder's (write all n bytes or none, never wait);
// the two ports may share one, from the same thread.
#pragma once

#include <cstdint>

#include "mppi_vs/firmware/status.hpp"
#include "mppi_vs/platform/joint_link.hpp"

namespace mppi_vs::platform {

/// What the command side of the link did; all counts since start().
struct CommandLinkStats {
  std::uint32_t sent = 0;        ///< command frames queued whole on the byte port
  std::uint32_t dropped = 0;     ///< command frames the byte port refused (not sent)
  std::uint32_t non_finite = 0;  ///< commands with a NaN or inf, sent as zero instead
  std::uint32_t reports = 0;     ///< report frames queued whole
  std::uint32_t reports_dropped = 0;
};

template <class Uart>
class LinkVelocityActuator {
 public:
  explicit LinkVelocityActuator(Uart& uart) : uart_(uart) {}

  /// Starts over: counts, command number 0, last command zero.
  void start() {
    stats_ = CommandLinkStats{};
    seq_ = 0;
    last_ = Vec6<float>::Zero();
  }

  /// The VelocityActuator port: sends twist v [m/s, rad/s], camera frame.
  /// A command with a non-finite component goes out as zero (the safe
  /// command) and is counted. A refused frame is not sent at all; its number
  /// is used up, so the joint controller sees the gap.
  void send(const Vec6<float>& v) {
    const bool finite = all_finite(v);
    last_ = finite ? v : Vec6<float>::Zero();
    if (!finite) ++stats_.non_finite;
    std::uint8_t f[joint_link::kCommandBytes];
    joint_link::encode_command(seq_++, last_, f);
    if (uart_.write(f, joint_link::kCommandBytes))
      ++stats_.sent;
    else
      ++stats_.dropped;
  }
  /// After send(): the control loop's status for that command, its frame's
  /// (LoopTick::frame_status), what its prediction was made of and the
  /// step's compute time [ns] (saturated at 2^32 - 1 ns), in a report frame
  /// with the command's number.
  void report(Status status, Status frame_status, const PredictionReport& prediction, std::uint64_t compute_ns) {
    std::uint8_t f[joint_link::kReportBytes];
    joint_link::Report r;
    r.status = static_cast<std::uint8_t>(status);
    r.frame_status = static_cast<std::uint8_t>(frame_status);
    r.prediction = prediction;
    r.compute_ns = static_cast<std::uint32_t>(compute_ns > 0xFFFFFFFFu ? 0xFFFFFFFFu : compute_ns);
    joint_link::encode_report(static_cast<std::uint16_t>(seq_ - 1u), r, f);
    if (uart_.write(f, joint_link::kReportBytes))
      ++stats_.reports;
    else
      ++stats_.reports_dropped;
  }
  /// The twist executed over the last period: the last command (no feedback).
  Vec6<float> applied() const { return last_; }
  /// The last command put on the line (zero for a non-finite one).
  const Vec6<float>& last() const { return last_; }

  const CommandLinkStats& stats() const { return stats_; }

 private:
  Uart& uart_;
  CommandLinkStats stats_;
  Vec6<float> last_ = Vec6<float>::Zero();
  std::uint16_t seq_ = 0;
};

/// The VelocityActuator port over the joint link for a joint controller
/// with odometry: applied() is the twist that the answer to the outstanding
/// joint request reports as executed (LinkJointEncoder::executed_twist),
/// else the last command. The control loop asks for it before it reads the
/// joints, so the caller polls the encoder until the answer is in first.
template <class Uart, class Encoder>
class OdometryLinkActuator {
 public:
  OdometryLinkActuator(Uart& uart, const Encoder& encoder) : link_(uart), encoder_(encoder) {}
  void start() { link_.start(); }
  void send(const Vec6<float>& v) { link_.send(v); }
  void report(Status status, Status frame_status, const PredictionReport& prediction, std::uint64_t compute_ns) {
    link_.report(status, frame_status, prediction, compute_ns);
  }
  Vec6<float> applied() const {
    Vec6<float> v;
    return encoder_.executed_twist(v) ? v : link_.applied();
  }
  const Vec6<float>& last() const { return link_.last(); }
  const CommandLinkStats& stats() const { return link_.stats(); }

 private:
  LinkVelocityActuator<Uart> link_;
  const Encoder& encoder_;
};

}  // namespace mppi_vs::platform
