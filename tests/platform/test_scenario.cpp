// The built-in scenario replayed on this target gives the hashes the host
// (x86-64) computed when the table was generated (three configurations). Run on x86-64 and under
// qemu-aarch64; the Cortex-M7 image checks the same hashes on the board.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <memory>

#include "mppi_vs/platform/scenario/configs.hpp"
#include "mppi_vs/platform/scenario/task113.inc"

using namespace mppi_vs;

namespace {
template <class Controller>
std::uint64_t replay_hash(int steps, bool joint_term = false) {
  auto c = std::make_unique<Controller>();
  EXPECT_EQ(scenario::configure_ibvs_case0(*c, kTask113Target, joint_term), Status::kOk);
  const afma6::Joints<double> q = scenario::joint_term_reading();
  const auto r = scenario::replay(
      *c, kTask113, steps, [] { return std::uint64_t{0}; }, joint_term ? &q : nullptr);
  EXPECT_EQ(r.status, Status::kOk);
  EXPECT_EQ(r.steps, steps);
  return r.hash;
}
}  // namespace

TEST(Scenario, EmbeddedConfigurationMatchesHostHash) {
  const std::uint64_t h = replay_hash<scenario::EmbeddedController>(kTask113Steps);
  std::printf("hash embedded=%016" PRIx64 "\n", h);
  EXPECT_EQ(h, kTask113HashEmbedded);
}

TEST(Scenario, PaperConfigurationMatchesHostHash) {
  const std::uint64_t h = replay_hash<scenario::PaperController>(kTask113PaperSteps);
  std::printf("hash paper=%016" PRIx64 "\n", h);
  EXPECT_EQ(h, kTask113HashPaper);
}

// The joint-limit term on, with a reading near the q0 bound: the same bits on
// every target, and not the plain run's (the term changes the commands).
TEST(Scenario, JointTermConfigurationMatchesHostHash) {
  const std::uint64_t h = replay_hash<scenario::EmbeddedController>(kTask113Steps, true);
  std::printf("hash joint_term=%016" PRIx64 "\n", h);
  EXPECT_EQ(h, kTask113HashJointTerm);
  EXPECT_NE(h, kTask113HashEmbedded);
}

TEST(Scenario, HashSeesEveryBit) {
  scenario::Fnv1a a, b;
  const float x = 0.25f, y = std::nextafter(0.25f, 1.0f);
  a.add(&x, sizeof x);
  b.add(&y, sizeof y);
  EXPECT_NE(a.h, b.h);
}
