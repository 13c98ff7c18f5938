// mppi_vs_joint_link_stream: writes the joint controller's side of the board
// image's joint-link scenario (scenario/joint_link_stream.hpp): the answers
// to the board's requests over the built-in scenario's periods, with their
// line faults, as raw bytes for QEMU's UART (-serial stdio < STREAM), and,
// if asked, the requests the board must send: 0..n, the last one after the
// last period.
//
//   mppi_vs_joint_link_stream STREAM.bin [REQUESTS.bin]
#include <cstdio>
#include <fstream>

#include "mppi_vs/platform/scenario/configs.hpp"
#include "mppi_vs/platform/scenario/joint_link_stream.hpp"
#include "mppi_vs/platform/scenario/task113.inc"

namespace {
bool write_requests(const char* path, int n) {
  namespace jl = mppi_vs::platform::joint_link;
  std::ofstream out(path, std::ios::binary);
  for (int k = 0; k <= n; ++k) {
    std::uint8_t f[jl::kRequestBytes];
    jl::encode_request(static_cast<std::uint16_t>(k), f);
    out.write(reinterpret_cast<const char*>(f), jl::kRequestBytes);
  }
  out.close();
  return static_cast<bool>(out);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace mppi_vs;
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: mppi_vs_joint_link_stream STREAM.bin [REQUESTS.bin]\n");
    return 2;
  }
  std::ofstream out(argv[1], std::ios::binary);
  const scenario::JointLinkFaults f = scenario::write_joint_link_answers(
      kTask113Steps, scenario::joint_term_reading(), [&](std::uint8_t b) { out.put(static_cast<char>(b)); });
  out.close();
  if (!out || (argc == 3 && !write_requests(argv[2], kTask113Steps))) {
    std::fprintf(stderr, "mppi_vs_joint_link_stream: cannot write the output\n");
    return 1;
  }
  std::printf("answers=%d bad_crc=%u stale=%u\n", kTask113Steps, f.bad_crc, f.stale);
  return 0;
}
