// Command line of mppi_vs_campaign.
#pragma once

#include <string>
#include <vector>

#include "mppi_vs/sim/campaign.hpp"
#include "mppi_vs/sim/cli.hpp"

namespace mppi_vs::sim {

struct CampaignOptions {
  std::string tests_path, poses_path;  ///< default: the committed files (MPPI_VS_CAMPAIGN_DATA)
  std::string test_set = "all", pose_set = "all";
  std::vector<int> test_ids, pose_ids;  ///< resolved from the sets
  int shard_index = 1, shard_count = 1;
  int jobs = 1;
  std::string out_path;     ///< JSON lines, appended; empty: stdout
  std::string report_path;  ///< Markdown report; empty: none
  std::string extra_args;   ///< mppi_vs_sim flags applied after every test's own
  std::string board_image;  ///< --board: every episode's controller runs in this image under QEMU
  bool early_stop = true;
  double hold_s = 10.0;
  bool progress = false;
  bool merge = false;
  std::vector<std::string> inputs;  ///< --merge: the JSON-line files
};

CliParse parse_campaign_cli(int argc, char** argv, CampaignOptions& opt, std::string& err);
/// Resolves --tests and --poses against the loaded files.
bool resolve_id_sets(CampaignOptions& opt, const std::vector<CampaignTest>& tests, size_t n_poses, std::string& err);
const char* campaign_help();

}  // namespace mppi_vs::sim
