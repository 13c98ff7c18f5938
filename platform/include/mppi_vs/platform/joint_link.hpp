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
// Frames, little-endian, CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no
// reflection) over the bytes from the type to the last payload byte:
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
#include <cstring>

#include "mppi_vs/model/types.hpp"

namespace mppi_vs::platform::joint_link {

inline constexpr std::uint8_t kSync0 = 0xA5, kSync1 = 0x5A;
inline constexpr std::uint8_t kTypeRequest = 0x01, kTypeAnswer = 0x81, kTypeCommand = 0x02;
inline constexpr int kRequestBytes = 7;
inline constexpr int kAnswerBytes = 55;
inline constexpr int kCommandBytes = 31;
/// Sync, type and sequence before the payload; the CRC after it.
inline constexpr int kHeaderBytes = 5, kFrameOverheadBytes = 7;

/// CRC-16/CCITT-FALSE of n bytes, continuing from crc.
inline std::uint16_t crc16(const std::uint8_t* p, int n, std::uint16_t crc = 0xFFFFu) {
  for (int i = 0; i < n; ++i) {
    unsigned c = crc ^ (static_cast<unsigned>(p[i]) << 8);
    for (int bit = 0; bit < 8; ++bit) c = (c & 0x8000u) ? (c << 1) ^ 0x1021u : c << 1;
    crc = static_cast<std::uint16_t>(c);
  }
  return crc;
}

namespace detail {
inline void put_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFFu);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline std::uint16_t get_u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
// The unsigned integer with a float type's size, to move its bits.
template <class T>
struct BitsOf;
template <>
struct BitsOf<float> {
  using type = std::uint32_t;
};
template <>
struct BitsOf<double> {
  using type = std::uint64_t;
};
/// v's IEEE-754 bits at p, little-endian.
template <class T>
inline void put_le(std::uint8_t* p, T v) {
  typename BitsOf<T>::type bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  for (unsigned i = 0; i < sizeof bits; ++i) p[i] = static_cast<std::uint8_t>(bits >> (8 * i));
}
/// The T whose IEEE-754 bits are at p, little-endian.
template <class T>
inline T get_le(const std::uint8_t* p) {
  using Bits = typename BitsOf<T>::type;
  Bits bits = 0;
  for (unsigned i = 0; i < sizeof bits; ++i) bits |= static_cast<Bits>(static_cast<Bits>(p[i]) << (8 * i));
  T v = 0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
/// Writes sync, type and sequence, then the CRC of bytes [2, n - 2).
inline void seal(std::uint8_t* f, int n, std::uint8_t type, std::uint16_t seq) {
  f[0] = kSync0;
  f[1] = kSync1;
  f[2] = type;
  put_u16(f + 3, seq);
  put_u16(f + n - 2, crc16(f + 2, n - 4));
}
}  // namespace detail

/// The board's request for the joints, number seq.
inline void encode_request(std::uint16_t seq, std::uint8_t (&out)[kRequestBytes]) {
  detail::seal(out, kRequestBytes, kTypeRequest, seq);
}

/// The joint controller's answer to request seq: joints q [m, rad].
inline void encode_answer(std::uint16_t seq, const Vec6<double>& q, std::uint8_t (&out)[kAnswerBytes]) {
  for (int i = 0; i < 6; ++i) detail::put_le(out + 5 + 8 * i, q(i));
  detail::seal(out, kAnswerBytes, kTypeAnswer, seq);
}

/// The board's command number seq: camera twist v [m/s, rad/s].
inline void encode_command(std::uint16_t seq, const Vec6<float>& v, std::uint8_t (&out)[kCommandBytes]) {
  for (int i = 0; i < 6; ++i) detail::put_le(out + 5 + 4 * i, v(i));
  detail::seal(out, kCommandBytes, kTypeCommand, seq);
}

/// Finds the frames of one type in a byte stream, one byte at a time; bytes
/// of other frames count as noise. After a bad CRC it looks for the next
/// frame start inside the bytes it already has, so a spurious sync pattern
/// in line noise does not cost the frame behind it.
template <std::uint8_t kType, int kBytes>
class FrameDecoder {
  static_assert(kBytes >= kFrameOverheadBytes, "FrameDecoder: a frame holds sync, type, sequence and CRC");

 public:
  static constexpr int kPayloadBytes = kBytes - kFrameOverheadBytes;
  enum class Event : std::uint8_t { kNone, kFrame, kBadCrc };

  /// Takes one byte; kFrame when it completes a frame with a good CRC (then
  /// sequence() and payload() hold it until the next kFrame), kBadCrc when it
  /// completes a bad one.
  Event feed(std::uint8_t b) {
    buf_[n_++] = b;
    if (!prefix_ok(0)) {
      drop_to_next_start(1);
      return Event::kNone;
    }
    if (n_ < kBytes) return Event::kNone;
    const bool good = crc16(buf_ + 2, kBytes - 4) == detail::get_u16(buf_ + kBytes - 2);
    if (!good) {
      drop_to_next_start(1);
      return Event::kBadCrc;
    }
    seq_ = detail::get_u16(buf_ + 3);
    std::memcpy(payload_, buf_ + kHeaderBytes, static_cast<std::size_t>(kPayloadBytes));
    n_ = 0;
    return Event::kFrame;
  }
  std::uint16_t sequence() const { return seq_; }
  const std::uint8_t* payload() const { return payload_; }
  /// Bytes discarded while looking for a frame start (line noise, other
  /// frames, or the bytes of a frame with a bad CRC before the next start).
  std::uint32_t dropped_bytes() const { return dropped_; }

 private:
  // Whether buf_[from, n_) can begin a frame: the sync and type bytes so far.
  bool prefix_ok(int from) const {
    const std::uint8_t head[3] = {kSync0, kSync1, kType};
    for (int i = 0; i < 3 && from + i < n_; ++i)
      if (buf_[from + i] != head[i]) return false;
    return true;
  }
  // Drops bytes up to the first position >= from that can begin a frame.
  void drop_to_next_start(int from) {
    int s = from;
    while (s < n_ && !prefix_ok(s)) ++s;
    dropped_ += static_cast<std::uint32_t>(s);
    n_ -= s;
    std::memmove(buf_, buf_ + s, static_cast<std::size_t>(n_));
  }

  std::uint8_t buf_[kBytes] = {};
  std::uint8_t payload_[kPayloadBytes > 0 ? kPayloadBytes : 1] = {};  // a request has none
  int n_ = 0;
  std::uint16_t seq_ = 0;
  std::uint32_t dropped_ = 0;
};

/// The board's side: answers, with the joints [m, rad] of the last one.
class AnswerDecoder : public FrameDecoder<kTypeAnswer, kAnswerBytes> {
 public:
  Vec6<double> joints() const {
    Vec6<double> q;
    for (int i = 0; i < 6; ++i) q(i) = detail::get_le<double>(payload() + 8 * i);
    return q;
  }
};

/// The joint controller's side: commands, with the twist [m/s, rad/s] of the
/// last one.
class CommandDecoder : public FrameDecoder<kTypeCommand, kCommandBytes> {
 public:
  Vec6<float> twist() const {
    Vec6<float> v;
    for (int i = 0; i < 6; ++i) v(i) = detail::get_le<float>(payload() + 4 * i);
    return v;
  }
};

/// The joint controller's side: requests (sequence() only).
using RequestDecoder = FrameDecoder<kTypeRequest, kRequestBytes>;

}  // namespace mppi_vs::platform::joint_link
