// The joint link: the serial protocol between the controller board and the
// robot's joint controller. Each period the board sends a request with a
// sequence number; the joint controller answers with the six joint positions
// it measured, echoing the number, so that a late answer to an earlier
// request is recognised as stale instead of being used as current. After
// computing the period's command the board sends it in a command frame with
// its own number, so the joint controller can tell a lost command by a gap.
// Numbers are u16 and wrap (after 21.8 min at 50 Hz): compare them modulo
// 2^16. Both start at 0 when the board (re)starts the link; in the board's
// order, command k follows request k + 1 and uses the joints of answer k.
//
// Frames (the framing and CRC of link_frame.hpp):
//   request  A5 5A 01 seq(u16)                            crc(u16)   7 bytes
//   answer   A5 5A 81 seq(u16) q0..q5 (IEEE-754 binary64) crc(u16)  55 bytes
//   command  A5 5A 02 seq(u16) v0..v5 (IEEE-754 binary32) crc(u16)  31 bytes
// q0..q2 in metres, q3..q5 in radians (the Afma6 joints, afma6.hpp); v the
// camera twist (vx, vy, vz [m/s], wx, wy, wz [rad/s]) in the camera frame,
// the firmware's float command. Values travel as their bits, so each side
// gets exactly the other's values; the receiver decides whether they are
// sane (observe_joints() on the board).
//
// Pure byte handling: no clock, no I/O, no allocation, bounded work per byte.
#pragma once

#include <cstdint>

#include "mppi_vs/model/types.hpp"
#include "mppi_vs/platform/link_frame.hpp"

namespace mppi_vs::platform::joint_link {

using link::crc16;
using link::FrameDecoder;
using link::kFrameOverheadBytes;
using link::kHeaderBytes;
using link::kSync0;
using link::kSync1;

inline constexpr std::uint8_t kTypeRequest = 0x01, kTypeAnswer = 0x81, kTypeCommand = 0x02;
inline constexpr int kRequestBytes = 7;
inline constexpr int kAnswerBytes = 55;
inline constexpr int kCommandBytes = 31;

/// The board's request for the joints, number seq.
inline void encode_request(std::uint16_t seq, std::uint8_t (&out)[kRequestBytes]) {
  link::detail::seal(out, kRequestBytes, kTypeRequest, seq);
}

/// The joint controller's answer to request seq: joints q [m, rad].
inline void encode_answer(std::uint16_t seq, const Vec6<double>& q, std::uint8_t (&out)[kAnswerBytes]) {
  for (int i = 0; i < 6; ++i) link::detail::put_le(out + 5 + 8 * i, q(i));
  link::detail::seal(out, kAnswerBytes, kTypeAnswer, seq);
}

/// The board's command number seq: camera twist v [m/s, rad/s].
inline void encode_command(std::uint16_t seq, const Vec6<float>& v, std::uint8_t (&out)[kCommandBytes]) {
  for (int i = 0; i < 6; ++i) link::detail::put_le(out + 5 + 4 * i, v(i));
  link::detail::seal(out, kCommandBytes, kTypeCommand, seq);
}

/// The board's side: answers, with the joints [m, rad] of the last one.
class AnswerDecoder : public FrameDecoder<kTypeAnswer, kAnswerBytes> {
 public:
  Vec6<double> joints() const {
    Vec6<double> q;
    for (int i = 0; i < 6; ++i) q(i) = link::detail::get_le<double>(payload() + 8 * i);
    return q;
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

}  // namespace mppi_vs::platform::joint_link
