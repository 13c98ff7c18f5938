// mppi_vs_gen_scenario: records the firmware image's built-in scenario
// (the first steps of task #113 with MPPI-IBVS CASE #0 at the embedded
// configuration) from the simulator, replays it with the host build at the
// embedded and the paper configuration, and writes the table and the two
// command hashes as a C++ include file.
//
//   mppi_vs_gen_scenario OUT.inc
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "mppi_vs/scenario/configs.hpp"
#include "mppi_vs/sim/flag_parser.hpp"
#include "mppi_vs/sim/scenario_recorder.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> words;
  std::string err;
  mppi_vs::sim::FlagParser p;
  p.add_positionals(words);
  const auto parsed = p.parse(mppi_vs::sim::FlagValues(argv + 1, argv + argc), err);
  if (parsed != mppi_vs::sim::CliParse::kOk || words.size() != 1) {
    std::fprintf(stderr, "usage: mppi_vs_gen_scenario OUT.inc\n");
    return parsed == mppi_vs::sim::CliParse::kHelp ? 0 : 2;
  }
  const std::string& path = words[0];
  std::ofstream out(path);
  if (!out) {
    std::fprintf(stderr, "mppi_vs_gen_scenario: cannot write %s\n", path.c_str());
    return 1;
  }
  out << mppi_vs::sim::task113_scenario_source();
  return 0;
}
