// The joint controller's side of the joint-link scenario: its answers to the
// board's requests 0..n-1, each carrying the same joints, with line faults
// in front of some of them. The host writes the stream to a file
// (mppi_vs_joint_link_stream), the board image reads it over its UART, and
// both use the counts returned here as the expected link statistics. The
// host then reads what the board sent back (check_board_output).
#pragma once

#include <cstddef>
#include <cstdint>

#include "mppi_vs/platform/joint_link.hpp"
#include "mppi_vs/scenario/replay.hpp"

namespace mppi_vs::scenario {

/// The faults written, and so the bad-CRC and stale counts the board must
/// see, provided no rejected frame holds a frame start (A5 5A 81) past its
/// first byte, which would count once more. That holds for the joint-term
/// reading the scenario uses: test_joint_link.cpp derives the counts from
/// the residues below and compares.
struct JointLinkFaults {
  std::uint32_t bad_crc = 0;
  std::uint32_t stale = 0;
};

/// Writes the answers to requests 0..n-1 through emit(byte). In front of
/// answer k (periods chosen by residues, so the faults mix):
///   k % 5 == 1   line noise without a frame start (only dropped bytes);
///   k % 9 == 4   a truncated answer header, which swallows the start of the
///                real answer until its CRC fails (one bad CRC), unless k
///                also has the corrupted copy below;
///   k % 7 == 2   a copy of the answer with one payload bit flipped (bad CRC);
///   k % 11 == 3  a well-formed answer to request k - 1 (stale).
template <class Emit>
JointLinkFaults write_joint_link_answers(int n, const Vec6<double>& q, Emit&& emit) {
  namespace jl = platform::joint_link;
  JointLinkFaults faults;
  std::uint8_t f[jl::kAnswerBytes];
  const auto put = [&](const std::uint8_t* p, int len) {
    for (int i = 0; i < len; ++i) emit(p[i]);
  };
  for (int k = 0; k < n; ++k) {
    const auto seq = static_cast<std::uint16_t>(k);
    const bool corrupt = k % 7 == 2;
    if (k % 5 == 1) {
      const std::uint8_t noise[] = {0x00, 0xFF, jl::kSync0, 0x13, jl::kSync1, jl::kSync0, jl::kSync1, 0x7E};
      put(noise, static_cast<int>(sizeof noise));
    }
    if (k % 9 == 4 && !corrupt) {
      const std::uint8_t header[] = {jl::kSync0, jl::kSync1, jl::kTypeAnswer, 0x07, 0x00};
      put(header, static_cast<int>(sizeof header));
      ++faults.bad_crc;
    }
    if (corrupt) {
      jl::encode_answer(seq, q, jl::no_odometry(), f);
      f[5 + k % 48] = static_cast<std::uint8_t>(f[5 + k % 48] ^ (1u << (k % 8)));
      put(f, jl::kAnswerBytes);
      ++faults.bad_crc;
    }
    if (k % 11 == 3) {
      jl::encode_answer(static_cast<std::uint16_t>(k - 1), q, jl::no_odometry(), f);
      put(f, jl::kAnswerBytes);
      ++faults.stale;
    }
    jl::encode_answer(seq, q, jl::no_odometry(), f);
    put(f, jl::kAnswerBytes);
  }
  return faults;
}

/// What the board put on the line, read strictly.
struct BoardOutputCheck {
  bool ok = false;
  int requests = 0;
  int commands = 0;
  std::uint64_t command_hash = 0;  ///< FNV-1a of the commands' float bits, as replay() hashes them
  std::size_t error_at = 0;        ///< byte offset of the first frame that is wrong, if !ok
  const char* error = "";
};

/// Reads the board's output over n periods; it must be exactly request 0,
/// then for each period k request k + 1 and command k (the encoder port
/// sends the next request before the step, the actuator port the command
/// after it), every frame with a good CRC and no other byte. The commands'
/// hash then must equal the board's own replay hash.
inline BoardOutputCheck check_board_output(const std::uint8_t* p, std::size_t size, int n) {
  namespace jl = platform::joint_link;
  BoardOutputCheck c;
  const auto fail = [&c](const char* why) {
    c.error = why;
    return c;
  };
  if (n < 0) return fail("negative period count");
  Fnv1a hash;
  std::size_t at = 0;
  for (int e = 0; e <= 2 * n; ++e) {
    const bool command = e > 0 && e % 2 == 0;
    const int len = command ? jl::kCommandBytes : jl::kRequestBytes;
    const auto seq = static_cast<std::uint16_t>(command ? e / 2 - 1 : (e + 1) / 2);
    c.error_at = at;
    if (size - at < static_cast<std::size_t>(len)) return fail("output ends early");
    const std::uint8_t* f = p + at;
    if (f[0] != jl::kSync0 || f[1] != jl::kSync1 || f[2] != (command ? jl::kTypeCommand : jl::kTypeRequest))
      return fail("not the expected frame type");
    if (jl::crc16(f + 2, len - 4) != platform::link::detail::get_u16(f + len - 2)) return fail("bad CRC");
    if (platform::link::detail::get_u16(f + 3) != seq) return fail("out of sequence");
    if (command) {
      float v[6];
      for (int i = 0; i < 6; ++i) v[i] = platform::link::detail::get_le<float>(f + jl::kHeaderBytes + 4 * i);
      hash.add(v, sizeof v);
      ++c.commands;
    } else {
      ++c.requests;
    }
    at += static_cast<std::size_t>(len);
  }
  c.error_at = at;
  c.command_hash = hash.h;
  if (at != size) return fail("bytes after the last command");
  c.ok = true;
  return c;
}

}  // namespace mppi_vs::scenario
