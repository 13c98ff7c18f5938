// The board-in-the-loop proof (mppi_vs_sim --board IMAGE --compare-host):
// the board's episode against the host's of the same task.
#pragma once

#include <string>
#include <vector>

#include "mppi_vs/sim/episode.hpp"

namespace mppi_vs::sim {

/// "IDENTICAL: ..." if both episodes have the same periods, each with the
/// same command bits and status, and the same summary apart from its timing
/// fields (max_compute_ms, board); else what differs first: the period with
/// both twists and statuses, or the summary fields.
std::string compare_with_host(const std::vector<TrajectorySample>& board, const EpisodeResult& board_result,
                              const std::vector<TrajectorySample>& host, const EpisodeResult& host_result,
                              const TaskSpec& spec);

}  // namespace mppi_vs::sim
