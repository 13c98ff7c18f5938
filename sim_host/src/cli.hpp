// Command line of mppi_vs_sim.
#pragma once

#include <string>

#include "mppi_vs/sim/episode.hpp"

namespace mppi_vs::sim {

struct CliOptions {
  TaskSpec spec;
  std::string trajectory_path;  ///< empty: no CSV
  std::string summary_path;     ///< empty or "-": stdout
  bool have_scheme = false;
  bool have_init = false;
};

enum class CliParse { kOk, kHelp, kError };

/// Fills opt from argv; on kError, err says what is wrong.
CliParse parse_cli(int argc, char** argv, CliOptions& opt, std::string& err);
const char* cli_help();

}  // namespace mppi_vs::sim
