// Records the firmware image's built-in scenario from the simulated world.
#pragma once

#include <string>
#include <vector>

#include "mppi_vs/scenario/configs.hpp"

namespace mppi_vs::sim {

struct RecordedScenario {
  scenario::Target target;
  std::vector<scenario::Step> steps;
  std::uint64_t closed_loop_hash = 0;  ///< hash of the commands of the recording run itself
};

/// Task #113 from oPc1*, MPPI-IBVS CASE #0 at the embedded configuration, in
/// closed loop with the simulated Afma6, for n control periods.
RecordedScenario record_task113(int n);

/// Steps of the scenario replayed at the embedded and at the paper configuration.
inline constexpr int kScenarioSteps = 50;
inline constexpr int kScenarioPaperSteps = 5;

/// The include file of the scenario: the table, and the host's hashes of the
/// commands replayed at both configurations, with the joint-limit term, and
/// with each model of the scheme sweep (scenario/scheme_sweep.hpp).
std::string task113_scenario_source();

}  // namespace mppi_vs::sim
