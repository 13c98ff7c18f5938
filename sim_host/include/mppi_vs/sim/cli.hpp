// Command line of mppi_vs_sim.
#pragma once

#include <string>
#include <vector>

#include "mppi_vs/sim/task.hpp"

namespace mppi_vs::sim {

struct CliOptions {
  TaskSpec spec;
  std::string trajectory_path;  ///< empty: no CSV
  std::string summary_path;     ///< empty or "-": stdout
  /// With --board: also run the episode on the host and compare them.
  bool compare_host = false;
  bool have_scheme = false;
  bool have_init = false;
};

enum class CliParse { kOk, kHelp, kError };

/// Fills opt from argv; on kError, err says what is wrong.
CliParse parse_cli(int argc, char** argv, CliOptions& opt, std::string& err);

/// Applies task flags of mppi_vs_sim (the same syntax, e.g. "--scheme
/// mppi-ibvs --case 2 --duration 90") to opt without requiring --init: the
/// campaign's test file uses them. False with the reason in err.
bool apply_task_flags(const std::vector<std::string>& tokens, CliOptions& opt, std::string& err);
const char* cli_help();

}  // namespace mppi_vs::sim
