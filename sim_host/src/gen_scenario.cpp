// mppi_vs_gen_scenario: records the firmware image's built-in scenario
// (the first steps of task #113 with MPPI-IBVS CASE #0 at the embedded
// configuration) from the simulator, replays it with the host build at the
// embedded and the paper configuration, and writes the table and the two
// command hashes as a C++ include file.
//
//   mppi_vs_gen_scenario OUT.inc
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "mppi_vs/scenario/configs.hpp"
#include "mppi_vs/sim/scenario_recorder.hpp"

int main(int argc, char** argv) {
  std::string path;
  CLI::App app;
  app.add_option("out", path)->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "usage: mppi_vs_gen_scenario OUT.inc\n");
    return e.get_exit_code() == 0 ? 0 : 2;
  }
  std::ofstream out(path);
  if (!out) {
    std::fprintf(stderr, "mppi_vs_gen_scenario: cannot write %s\n", path.c_str());
    return 1;
  }
  out << mppi_vs::sim::task113_scenario_source();
  return 0;
}
