// mppi_vs_sim: runs one visual-servoing task in the simulated Afma6 world
// and prints (or writes) a JSON summary. See --help.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "mppi_vs/sim/cli.hpp"
#include "mppi_vs/sim/episode.hpp"
#include "mppi_vs/sim/report.hpp"

int main(int argc, char** argv) {
  using namespace mppi_vs::sim;
  CliOptions opt;
  std::string err;
  const CliParse parsed = parse_cli(argc, argv, opt, err);
  if (parsed == CliParse::kHelp) {
    std::fputs(cli_help(), stdout);
    return 0;
  }
  if (parsed == CliParse::kError) {
    std::fprintf(stderr, "mppi_vs_sim: %s\nTry 'mppi_vs_sim --help'.\n", err.c_str());
    return 2;
  }
  std::vector<TrajectorySample> traj;
  const auto result = run_episode(opt.spec, opt.trajectory_path.empty() ? nullptr : &traj, &err);
  if (!result) {
    std::fprintf(stderr, "mppi_vs_sim: %s\n", err.c_str());
    return 2;
  }
  if (!opt.trajectory_path.empty()) {
    std::ofstream f(opt.trajectory_path);
    if (!f) {
      std::fprintf(stderr, "mppi_vs_sim: cannot write %s\n", opt.trajectory_path.c_str());
      return 1;
    }
    write_trajectory_csv(f, traj);
  }
  const std::string json = summary_json(opt.spec, *result);
  if (opt.summary_path.empty() || opt.summary_path == "-") {
    std::cout << json << "\n";
  } else {
    std::ofstream f(opt.summary_path);
    if (!f) {
      std::fprintf(stderr, "mppi_vs_sim: cannot write %s\n", opt.summary_path.c_str());
      return 1;
    }
    f << json << "\n";
  }
  return 0;
}
