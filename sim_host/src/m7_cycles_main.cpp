// mppi_vs_m7_cycles: the Cortex-M7 cycle budget of a firmware image, from a
// QEMU exec log on standard input (sim_host/scripts/m7-cycle-budget.sh runs
// the image and pipes the log). Each controller run of the image is the work
// before one of its report lines ("config=NAME steps=N ..." or
// "scheme=NAME steps=N ..."); the image's own output is read from --report.
// With --profile FILE, also each guest instruction address's executed
// instructions and model cycles over the whole log, one "ADDRESS
// INSTRUCTIONS CYCLES" line each (hex address; sim_host/scripts/m7-profile.sh
// maps them onto source lines). With --segments-at FUNCTION instead, the
// counts of each segment of the log between entries into FUNCTION, one line
// each (sim_host/scripts/board-cycles.sh: the board image's periods).
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "mppi_vs/qemu_op_count.hpp"
#include "mppi_vs/sim/flag_parser.hpp"

namespace {

struct Run {
  std::string name;
  int steps = 0;
};

// The controller runs the image reported, in order.
std::vector<Run> read_report(const char* path) {
  std::vector<Run> runs;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("scheme=", 0) != 0 && line.rfind("config=", 0) != 0) continue;
    Run r;
    const std::size_t eq = line.find('='), sp = line.find(' '), st = line.find("steps=");
    r.name = line.substr(eq + 1, sp - eq - 1);
    if (st != std::string::npos) r.steps = std::atoi(line.c_str() + st + 6);
    if (r.steps > 0) runs.push_back(r);
  }
  return runs;
}

bool write_profile(const std::string& path, const std::map<std::uint32_t, mppi_vs::sim::OpCounts>& by_address) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  for (const auto& [address, c] : by_address)
    std::fprintf(f, "%08" PRIx32 " %" PRIu64 " %.0f\n", address, c.instructions, mppi_vs::sim::m7_cycles(c));
  return std::fclose(f) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string report_path, profile_path, segments_at;
  mppi_vs::sim::FlagParser p;
  p.add_valued("--segments-at", 1, [&segments_at](const mppi_vs::sim::FlagValues& v) {
    return v.size() == 1 && !v[0].empty() ? (segments_at = v[0], std::string()) : "--segments-at expects a function";
  });
  p.add_valued("--profile", 1, [&profile_path](const mppi_vs::sim::FlagValues& v) {
    return v.size() == 1 && !v[0].empty() ? (profile_path = v[0], std::string()) : "--profile expects a file name";
  });
  p.add_valued("--report", 1, [&report_path](const mppi_vs::sim::FlagValues& v) {
    return v.size() == 1 && !v[0].empty() ? (report_path = v[0], std::string()) : "--report expects a file name";
  });
  std::string err;
  const auto parsed = p.parse(mppi_vs::sim::FlagValues(argv + 1, argv + argc), err);
  if (parsed == mppi_vs::sim::CliParse::kOk && !segments_at.empty()) {
    // One line per segment: the work from one entry of the function to the next.
    std::ios::sync_with_stdio(false);
    const auto segments = mppi_vs::sim::count_ops_by_segment(std::cin, segments_at);
    std::printf("segment instructions fdiv_sqrt_f32 fdiv_sqrt_f64 idiv model_cycles\n");
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const auto& c = segments[i];
      std::printf("%zu %" PRIu64 " %" PRIu64 " %" PRIu64 " %" PRIu64 " %.0f\n", i, c.instructions, c.fdiv32 + c.fsqrt32,
                  c.fdiv64 + c.fsqrt64, c.idiv, mppi_vs::sim::m7_cycles(c));
    }
    return 0;
  }
  if (parsed != mppi_vs::sim::CliParse::kOk || report_path.empty()) {
    if (!err.empty()) std::fprintf(stderr, "mppi_vs_m7_cycles: %s\n", err.c_str());
    std::fprintf(stderr,
                 "usage: mppi_vs_m7_cycles --report IMAGE_OUTPUT [--profile FILE] < QEMU_EXEC_LOG\n"
                 "       mppi_vs_m7_cycles --segments-at FUNCTION < QEMU_EXEC_LOG\n");
    return parsed == mppi_vs::sim::CliParse::kHelp ? 0 : 2;
  }
  std::ios::sync_with_stdio(false);  // tens of millions of log lines
  std::map<std::uint32_t, mppi_vs::sim::OpCounts> by_address;
  const std::vector<mppi_vs::sim::OpCounts> segments =
      mppi_vs::sim::count_ops_by_segment(std::cin, "printf", profile_path.empty() ? nullptr : &by_address);
  if (!profile_path.empty() && !write_profile(profile_path, by_address)) {
    std::fprintf(stderr, "mppi_vs_m7_cycles: cannot write %s\n", profile_path.c_str());
    return 1;
  }
  const std::vector<Run> runs = read_report(report_path.c_str());
  // A controller run is millions of instructions; a report line a few thousand.
  std::vector<mppi_vs::sim::OpCounts> work;
  for (const auto& s : segments)
    if (s.instructions >= 1000000) work.push_back(s);
  if (work.size() != runs.size() || runs.empty()) {
    std::fprintf(stderr, "m7_cycles: %zu controller runs in the log, %zu in the report; the runs' totals:\n",
                 work.size(), runs.size());
    for (const auto& c : work) {
      const std::uint64_t f32 = c.fdiv32 + c.fsqrt32, f64 = c.fdiv64 + c.fsqrt64;
      std::fprintf(stderr, "  instructions %" PRIu64 " VDIV/VSQRT.F32 %" PRIu64 " VDIV/VSQRT.F64 %" PRIu64 "\n",
                   c.instructions, f32, f64);
    }
    return 1;
  }
  std::printf(
      "| run | instructions / step | VDIV+VSQRT.F32 / step | VDIV+VSQRT.F64 / step | cycles / step | ms at 600 MHz | "
      "margin on 20 ms |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& c = work[i];
    const double n = runs[i].steps, cycles = mppi_vs::sim::m7_cycles(c) / n, ms = cycles / 600e3;
    std::printf("| %s | %.2f M | %.1f k | %.1f k | %.2f M | %.1f | %.0f %% |\n", runs[i].name.c_str(),
                static_cast<double>(c.instructions) / n / 1e6, static_cast<double>(c.fdiv32 + c.fsqrt32) / n / 1e3,
                static_cast<double>(c.fdiv64 + c.fsqrt64) / n / 1e3, cycles / 1e6, ms, 100.0 * (1.0 - ms / 20.0));
  }
  return 0;
}
