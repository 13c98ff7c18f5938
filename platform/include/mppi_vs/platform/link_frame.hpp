// The framing that the board's serial links share (joint_link.hpp,
// feature_link.hpp): a frame is
//   A5 5A type(u8) seq(u16) payload crc(u16)
// little-endian, the CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no
// reflection) over the bytes from the type to the last payload byte. Values
// travel as their IEEE-754 bits, so each side gets exactly the other's.
//
// Pure byte handling: no clock, no I/O, no allocation, bounded work per byte.
#pragma once

#include <cstdint>
#include <cstring>

namespace mppi_vs::platform::link {

inline constexpr std::uint8_t kSync0 = 0xA5, kSync1 = 0x5A;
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
// The unsigned integer with a value type's size, to move its bits.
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
template <>
struct BitsOf<std::uint32_t> {
  using type = std::uint32_t;
};
template <>
struct BitsOf<std::uint64_t> {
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

}  // namespace mppi_vs::platform::link
