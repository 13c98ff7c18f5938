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

#include "mppi_vs/platform/scenario/configs.hpp"
#include "mppi_vs/sim/scenario_recorder.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: mppi_vs_gen_scenario OUT.inc\n");
    return 2;
  }
  std::ofstream out(argv[1]);
  if (!out) {
    std::fprintf(stderr, "mppi_vs_gen_scenario: cannot write %s\n", argv[1]);
    return 1;
  }
  out << mppi_vs::sim::task113_scenario_source();
  return 0;
}
