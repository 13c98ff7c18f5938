// Episode outputs: the JSON summary and the trajectory CSV.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "mppi_vs/sim/episode.hpp"

namespace mppi_vs::sim {

/// One-line JSON object with the task and its outcome.
std::string summary_json(const TaskSpec& spec, const EpisodeResult& r);

/// Header and one row per control period: t, q0..q5, v_c (6), oPc (t, theta-u
/// in deg), u1 v1 .. u4 v4, feature error, status, joint-limit stop.
void write_trajectory_csv(std::ostream& os, const std::vector<TrajectorySample>& traj);

}  // namespace mppi_vs::sim
