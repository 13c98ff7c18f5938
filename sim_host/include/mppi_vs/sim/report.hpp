// Episode outputs: the JSON summary and the trajectory CSV.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "mppi_vs/sim/episode.hpp"

namespace mppi_vs::sim {

/// The feature-path counts as a JSON object, and back (false: not one);
/// the summary and the campaign's lines share them.
nlohmann::json feature_path_json(const FeaturePathCounts& c);
bool parse_feature_path(const nlohmann::json& j, FeaturePathCounts& c);

/// One-line JSON object with the task and its outcome.
std::string summary_json(const TaskSpec& spec, const EpisodeResult& r);

/// Header and one row per control period: t, q0..q5, v_c (6), oPc (t, theta-u
/// in deg), u1 v1 .. u4 v4, feature error, status, joint-limit stop.
void write_trajectory_csv(std::ostream& os, const std::vector<TrajectorySample>& traj);

}  // namespace mppi_vs::sim
