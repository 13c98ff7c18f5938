// The committed scenario table is what the simulator records now, and
// replaying it reproduces the commands of the recording run itself.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "mppi_vs/scenario/configs.hpp"
#include "mppi_vs/sim/scenario_recorder.hpp"

using namespace mppi_vs;

TEST(ScenarioTable, CommittedTableIsCurrent) {
  std::ifstream f(MPPI_VS_SCENARIO_TABLE);
  ASSERT_TRUE(f) << MPPI_VS_SCENARIO_TABLE;
  std::stringstream committed;
  committed << f.rdbuf();
  EXPECT_EQ(committed.str(), sim::task113_scenario_source())
      << "regenerate: mppi_vs_gen_scenario " << MPPI_VS_SCENARIO_TABLE;
}

TEST(ScenarioTable, ReplayReproducesTheRecordingRun) {
  const sim::RecordedScenario rec = sim::record_task113(sim::kScenarioSteps);
  auto c = std::make_unique<scenario::EmbeddedController>();
  ASSERT_EQ(scenario::configure_ibvs_case0(*c, rec.target), Status::kOk);
  const auto r = scenario::replay(*c, rec.steps.data(), sim::kScenarioSteps, [] { return std::uint64_t{0}; });
  EXPECT_EQ(r.hash, rec.closed_loop_hash);
}
