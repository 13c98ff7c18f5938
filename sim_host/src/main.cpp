// mppi_vs_sim: runs one visual-servoing task in the simulated Afma6 world
// and prints (or writes) a JSON summary. See --help.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "mppi_vs/sim/board_compare.hpp"
#include "mppi_vs/sim/board_link.hpp"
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
  if (!opt.spec.board_image.empty()) {
    const std::string mismatch = board_configuration_mismatch(opt.spec);
    if (!mismatch.empty()) {
      std::fprintf(stderr, "mppi_vs_sim: --board: %s\n", mismatch.c_str());
      return 2;
    }
  }
  std::vector<TrajectorySample> traj;
  const bool keep_trajectory = !opt.trajectory_path.empty() || opt.compare_host;
  const auto result = run_episode(opt.spec, keep_trajectory ? &traj : nullptr, &err);
  if (!result) {
    std::fprintf(stderr, "mppi_vs_sim: %s\n", err.c_str());
    return err.rfind("--board:", 0) == 0 ? 1 : 2;  // the image failed; else the task cannot start
  }
  int status = 0;
  if (opt.compare_host) {
    TaskSpec host_spec = opt.spec;
    host_spec.board_image.clear();
    std::vector<TrajectorySample> host_traj;
    const auto host = run_episode(host_spec, &host_traj, &err);
    const std::string verdict = host ? compare_with_host(traj, *result, host_traj, *host, opt.spec) : err;
    std::fprintf(stderr, "%s\n", verdict.c_str());
    if (verdict.rfind("IDENTICAL", 0) != 0) status = 1;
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
  return status;
}
