// Shared helper of the simulator tests.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mppi_vs/sim/episode.hpp"

namespace mppi_vs::test {

/// Runs an episode that must be able to start; the result (default if not).
inline sim::EpisodeResult run_task(const sim::TaskSpec& t, std::vector<sim::TrajectorySample>* traj = nullptr) {
  std::string err;
  const auto r = sim::run_episode(t, traj, &err);
  EXPECT_TRUE(r.has_value()) << err;
  return r.value_or(sim::EpisodeResult{});
}

}  // namespace mppi_vs::test
