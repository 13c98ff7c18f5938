// The joint link: the serial protocol between the controller board and the
// robot's joint controller. Each period the board sends a request with a
// sequence number; the joint controller answers with the six joint positions
// it measured and the camera twist it executed over its last period (its
// odometry), echoing the number, so that a late answer to an earlier
// request is recognised as stale instead of being used as current. After
// computing the period's command the board sends it in a command frame with
// its own number, so the joint controller can tell a lost command by a gap,
// and then a report with the same number: the control loop's status for the
// command (a zero twist with a status other than ok is a safe stop) and the
// period's compute time. Numbers are u16 and wrap (after 21.8 min at 50 Hz):
// compare them modulo 2^16. Both start at 0 when the board (re)starts the
// link; in the board's order, command k follows request k + 1 and uses the
// joints of answer k.
//
// Frames (the framing and CRC of link_frame.hpp):
//   request  A5 5A 01 seq(u16)                                      crc(u16)   7 bytes
//   answer   A5 5A 81 seq(u16) q0..q5 (binary64) e0..e5 (binary32) crc(u16)  79 bytes
//   command  A5 5A 02 seq(u16) v0..v5 (binary32)                    crc(u16)  31 bytes
//   report   A5 5A 03 seq(u16) status(u8) frame(u8) prediction(4 x u8)
//            compute_ns(u32) crc(u16)                                17 bytes
// q0..q2 in metres, q3..q5 in radians (the Afma6 joints, afma6.hpp); v the
// camera twist (vx, vy, vz [m/s], wx, wy, wz [rad/s]) in the camera frame,
// the firmware's float command; e the twist the robot executed over the
// period of the last command it had when it answered, in the same frame and
// units (cVe eJe qdot; shorter than the command after a saturation or a
// joint-limit stop), NaN in every component from a joint controller without
// odometry (the board then takes its last command as executed, ports.hpp).
// status is the firmware's Status code (status.hpp), compute_ns the time
// the control step took on the board's clock [ns]. Values travel as their
// bits, so each side gets exactly the other's values; the receiver decides
// whether they are sane (observe_joints() on the board).
//
// Per period the line carries 79 bytes to the board (6.9 ms of the 20 ms
// period at 115200 baud, 10 bits a byte) and 50 from it (4.3 ms).
//
// Pure byte handling: no clock, no I/O, no allocation, bounded work per byte.
#pragma once

#include <cstdint>
#include <limits>

#include "mppi_vs/firmware/frame_predictor.hpp"
#include "mppi_vs/model/types.hpp"
#include "mppi_vs/platform/link_frame.hpp"

namespace mppi_vs::platform::joint_link {

using link::crc16;
using link::FrameDecoder;
using link::kFrameOverheadBytes;
using link::kHeaderBytes;
using link::kSync0;
using link::kSync1;

inline constexpr std::uint8_t kTypeRequest = 0x01, kTypeAnswer = 0x81, kTypeCommand = 0x02, kTypeReport = 0x03;
inline constexpr int kRequestBytes = 7;
inline constexpr int kAnswerBytes = 79;
inline constexpr int kCommandBytes = 31;
inline constexpr int kReportBytes = 17;

/// The executed twist of a joint controller without odometry.
inline Vec6<float> no_odometry() { return Vec6<float>::Constant(std::numeric_limits<float>::quiet_NaN()); }

/// The board's request for the joints, number seq.
inline void encode_request(std::uint16_t seq, std::uint8_t (&out)[kRequestBytes]) {
  link::detail::seal(out, kRequestBytes, kTypeRequest, seq);
}

/// The joint controller's answer to request seq: joints q [m, rad] and the
/// twist executed over its last period [m/s, rad/s] (no_odometry() if none).
inline void encode_answer(std::uint16_t seq, const Vec6<double>& q, const Vec6<float>& executed,
                          std::uint8_t (&out)[kAnswerBytes]) {
  for (int i = 0; i < 6; ++i) link::detail::put_le(out + 5 + 8 * i, q(i));
  for (int i = 0; i < 6; ++i) link::detail::put_le(out + 53 + 4 * i, executed(i));
  link::detail::seal(out, kAnswerBytes, kTypeAnswer, seq);
}

/// The board's command number seq: camera twist v [m/s, rad/s].
inline void encode_command(std::uint16_t seq, const Vec6<float>& v, std::uint8_t (&out)[kCommandBytes]) {
  for (int i = 0; i < 6; ++i) link::detail::put_le(out + 5 + 4 * i, v(i));
  link::detail::seal(out, kCommandBytes, kTypeCommand, seq);
}

/// What the board's loop made of one period (LoopTick): its status, the
/// frame's (why none was used), what its prediction was made of, and the
/// step's compute time [ns] (saturated at 2^32 - 1).
struct Report {
  std::uint8_t status = 0, frame_status = 0;
  PredictionReport prediction;  ///< its frame field is frame_status
  std::uint32_t compute_ns = 0;
};

/// The board's report on command seq.
inline void encode_report(std::uint16_t seq, const Report& r, std::uint8_t (&out)[kReportBytes]) {
  out[5] = r.status;
  out[6] = r.frame_status;
  out[7] = r.prediction.frame_age;
  out[8] = r.prediction.predicted_mask;
  out[9] = r.prediction.gated_mask;
  out[10] = r.prediction.periods_bridged;
  link::detail::put_le(out + 11, r.compute_ns);
  link::detail::seal(out, kReportBytes, kTypeReport, seq);
}

/// The board's side: answers, with the joints [m, rad] and the executed
/// twist [m/s, rad/s] of the last one.
class AnswerDecoder : public FrameDecoder<kTypeAnswer, kAnswerBytes> {
 public:
  Vec6<double> joints() const {
    Vec6<double> q;
    for (int i = 0; i < 6; ++i) q(i) = link::detail::get_le<double>(payload() + 8 * i);
    return q;
  }
  Vec6<float> executed_twist() const {
    Vec6<float> v;
    for (int i = 0; i < 6; ++i) v(i) = link::detail::get_le<float>(payload() + 48 + 4 * i);
    return v;
  }
};

/// The joint controller's side: commands, with the twist [m/s, rad/s] of the
/// last one.
class CommandDecoder : public FrameDecoder<kTypeCommand, kCommandBytes> {
 public:
  Vec6<float> twist() const {
    Vec6<float> v;
    for (int i = 0; i < 6; ++i) v(i) = link::detail::get_le<float>(payload() + 4 * i);
    return v;
  }
};

/// The joint controller's side: requests (sequence() only).
using RequestDecoder = FrameDecoder<kTypeRequest, kRequestBytes>;

/// The joint controller's side: reports, with the status codes and compute
/// time [ns] of the last one.
class ReportDecoder : public FrameDecoder<kTypeReport, kReportBytes> {
 public:
  Report report() const { return report_of(payload()); }
  /// The report in a frame's payload.
  static Report report_of(const std::uint8_t* payload) {
    Report r;
    r.status = payload[0];
    r.frame_status = payload[1];
    r.prediction.frame = static_cast<Status>(payload[1]);
    r.prediction.frame_age = payload[2];
    r.prediction.predicted_mask = payload[3];
    r.prediction.gated_mask = payload[4];
    r.prediction.periods_bridged = payload[5];
    r.compute_ns = link::detail::get_le<std::uint32_t>(payload + 6);
    return r;
  }
};

}  // namespace mppi_vs::platform::joint_link
