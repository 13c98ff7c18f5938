// mppi_vs_joint_link_stream: the joint controller's side of the board
// image's joint-link scenario (scenario/joint_link_stream.hpp).
//
//   mppi_vs_joint_link_stream STREAM.bin
//     writes the answers to the board's requests over the built-in
//     scenario's periods, with their line faults, as raw bytes for QEMU's
//     UART (-serial stdio < STREAM);
//   mppi_vs_joint_link_stream --check BOARD_OUTPUT.bin
//     reads what the board sent (-serial stdio > BOARD_OUTPUT): it must be
//     the requests and commands in order, every frame good, and the commands
//     decoded from the line must hash to the joint-term image's value.
//     Prints MATCH and exits 0 if so.
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "mppi_vs/scenario/configs.hpp"
#include "mppi_vs/scenario/joint_link_stream.hpp"
#include "mppi_vs/scenario/task113.inc"
#include "mppi_vs/sim/flag_parser.hpp"

namespace {
using namespace mppi_vs;

int write_stream(const char* path) {
  std::ofstream out(path, std::ios::binary);
  const scenario::JointLinkFaults f = scenario::write_joint_link_answers(
      kTask113Steps, scenario::joint_term_reading(), [&](std::uint8_t b) { out.put(static_cast<char>(b)); });
  out.close();
  if (!out) {
    std::fprintf(stderr, "mppi_vs_joint_link_stream: cannot write %s\n", path);
    return 1;
  }
  std::printf("answers=%d bad_crc=%u stale=%u\n", kTask113Steps, f.bad_crc, f.stale);
  return 0;
}

int check_output(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "mppi_vs_joint_link_stream: cannot read %s\n", path);
    return 1;
  }
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const scenario::BoardOutputCheck c = scenario::check_board_output(bytes.data(), bytes.size(), kTask113Steps);
  const bool hash_ok = c.ok && c.command_hash == kTask113HashJointTerm;
  std::printf("board output: %zu bytes, requests=%d commands=%d", bytes.size(), c.requests, c.commands);
  if (!c.ok) {
    std::printf(" MISMATCH: %s at byte %zu\n", c.error, c.error_at);
    return 1;
  }
  std::printf(" commands' hash from the line=%016" PRIx64 " expected=%016" PRIx64 " %s\n", c.command_hash,
              static_cast<std::uint64_t>(kTask113HashJointTerm), hash_ok ? "MATCH" : "MISMATCH");
  return hash_ok ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv) {
  std::string check_path, err;
  std::vector<std::string> words;
  mppi_vs::sim::FlagParser p;
  p.add_valued("--check", 1, [&check_path](const mppi_vs::sim::FlagValues& v) {
    return v.size() == 1 && !v[0].empty() ? (check_path = v[0], std::string()) : "--check expects a file name";
  });
  p.add_positionals(words);
  const auto parsed = p.parse(mppi_vs::sim::FlagValues(argv + 1, argv + argc), err);
  if (!err.empty()) std::fprintf(stderr, "mppi_vs_joint_link_stream: %s\n", err.c_str());
  if (parsed == mppi_vs::sim::CliParse::kOk && words.size() == 1 && check_path.empty())
    return write_stream(words[0].c_str());
  if (parsed == mppi_vs::sim::CliParse::kOk && words.empty() && !check_path.empty())
    return check_output(check_path.c_str());
  std::fprintf(stderr, "usage: mppi_vs_joint_link_stream STREAM.bin | --check BOARD_OUTPUT.bin\n");
  return 2;
}
