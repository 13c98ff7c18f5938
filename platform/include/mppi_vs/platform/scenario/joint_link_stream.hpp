// The joint controller's side of the joint-link scenario: its answers to the
// board's requests 0..n-1, each carrying the same joints, with line faults
// in front of some of them. The host writes the stream to a file
// (mppi_vs_joint_link_stream), the board image reads it over its UART, and
// both use the counts returned here as the expected link statistics.
#pragma once

#include <cstdint>

#include "mppi_vs/platform/joint_link.hpp"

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
      jl::encode_answer(seq, q, f);
      f[5 + k % 48] = static_cast<std::uint8_t>(f[5 + k % 48] ^ (1u << (k % 8)));
      put(f, jl::kAnswerBytes);
      ++faults.bad_crc;
    }
    if (k % 11 == 3) {
      jl::encode_answer(static_cast<std::uint16_t>(k - 1), q, f);
      put(f, jl::kAnswerBytes);
      ++faults.stale;
    }
    jl::encode_answer(seq, q, f);
    put(f, jl::kAnswerBytes);
  }
  return faults;
}

}  // namespace mppi_vs::scenario
