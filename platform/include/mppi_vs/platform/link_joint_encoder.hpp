// The JointEncoder port over the joint link (joint_link.hpp): each read()
// takes the answer to the request sent one period earlier and sends the
// next request, so the joint controller answers while the board computes.
// The reading is the joints at the previous request, about one period old.
//
// Byte port (any type with these members): it must buffer what the line
// brings between two reads, as the board's IrqCmsdkUart does with its
// interrupt-filled ring; neither call may wait.
//   bool read_byte(std::uint8_t& b);           false if no byte is waiting
//   bool write(const std::uint8_t* p, int n);  all n bytes queued, or none
#pragma once

#include <cstdint>

#include "mppi_vs/platform/joint_link.hpp"

namespace mppi_vs::platform {

/// What the link saw; all counts since start().
struct JointLinkStats {
  std::uint32_t answers = 0;           ///< answers to the outstanding request, handed to the reader
  std::uint32_t stale = 0;             ///< good answers with another sequence number (a late one), ignored
  std::uint32_t bad_crc = 0;           ///< frame starts (sync and type) whose CRC failed
  std::uint32_t timeouts = 0;          ///< periods whose request got no answer in time
  std::uint32_t requests_dropped = 0;  ///< requests the byte port refused (not sent)
};

/// kMaxBytesPerPoll bounds the work of one poll(). The default is more than
/// the line carries in a period (230 bytes at 115200 baud and 20 ms), so one
/// poll per period reaches the answer through whatever noise and late
/// answers came before it.
template <class Uart, int kMaxBytesPerPoll = 256>
class LinkJointEncoder {
 public:
  explicit LinkJointEncoder(Uart& uart) : uart_(uart) {}

  /// Starts over (counts, decoder, sequence 0) and sends the first request;
  /// call once before the first read().
  void start() {
    stats_ = JointLinkStats{};
    decoder_ = joint_link::AnswerDecoder{};
    seq_ = 0;
    send_request();
  }

  /// Takes the bytes waiting (at most kMaxBytesPerPoll), up to the answer
  /// to the outstanding request; the bytes after it stay in the byte port.
  void poll() {
    for (int i = 0; i < kMaxBytesPerPoll && !answered_; ++i) {
      std::uint8_t b = 0;
      if (!uart_.read_byte(b)) return;
      const auto e = decoder_.feed(b);
      if (e == joint_link::AnswerDecoder::Event::kBadCrc) ++stats_.bad_crc;
      if (e != joint_link::AnswerDecoder::Event::kFrame) continue;
      if (decoder_.sequence() != seq_) {
        ++stats_.stale;
        continue;
      }
      answer_ = decoder_.joints();
      executed_ = decoder_.executed_twist();
      answered_ = true;
    }
  }
  /// Whether the outstanding request has its answer.
  bool answered() const { return answered_; }
  /// The twist [m/s, rad/s] that the answer to the outstanding request
  /// reports as executed; false if it has not come, or the joint controller
  /// has no odometry (a component not finite).
  bool executed_twist(Vec6<float>& v) const {
    if (!answered_ || !executed_.allFinite()) return false;
    v = executed_;
    return true;
  }

  /// The JointEncoder port: the joints [m, rad] of the answer to the last
  /// request, false if it has not come (a timeout); then the next request.
  bool read(Vec6<double>& q) {
    poll();
    const bool ok = answered_;
    if (ok) {
      q = answer_;
      ++stats_.answers;
    } else {
      ++stats_.timeouts;
    }
    ++seq_;
    send_request();
    return ok;
  }

  const JointLinkStats& stats() const { return stats_; }
  /// Bytes the decoder discarded looking for a frame start, since start().
  std::uint32_t dropped_bytes() const { return decoder_.dropped_bytes(); }

 private:
  // A refused request is not sent at all: this period's read times out.
  void send_request() {
    answered_ = false;
    std::uint8_t f[joint_link::kRequestBytes];
    joint_link::encode_request(seq_, f);
    if (!uart_.write(f, joint_link::kRequestBytes)) ++stats_.requests_dropped;
  }

  Uart& uart_;
  joint_link::AnswerDecoder decoder_;
  JointLinkStats stats_;
  Vec6<double> answer_ = Vec6<double>::Zero();
  Vec6<float> executed_ = Vec6<float>::Zero();
  std::uint16_t seq_ = 0;
  bool answered_ = false;
};

}  // namespace mppi_vs::platform
