// The built-in scenario replayed on this target gives the hashes the host
// (x86-64) computed when the table was generated (three configurations of
// CASE #0 and the sweep over the other models). Run on x86-64 and under
// qemu-aarch64; the Cortex-M7 images check the same hashes on the board.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <iterator>
#include <memory>
#include <set>
#include <type_traits>

#include "mppi_vs/scenario/configs.hpp"
#include "mppi_vs/scenario/fault_replay.hpp"
#include "mppi_vs/scenario/scheme_sweep.hpp"
#include "mppi_vs/scenario/task113.inc"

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

// The board's configuration (the default profile with the joint-limit term)
// replayed on Controller: the hash, and the status of the replay.
template <class Controller>
scenario::ReplayResult default_profile_replay() {
  auto c = std::make_unique<Controller>();
  EXPECT_EQ(scenario::configure_ibvs_default(*c, kTask113Target), Status::kOk);
  const afma6::Joints<double> q = scenario::joint_term_reading();
  return scenario::replay(
      *c, kTask113, kTask113Steps, [] { return std::uint64_t{0}; }, &q);
}

// The board's configuration: the default profile (adaptive temperature,
// C-IBVS ancillary proposal, antithetic pairs, noise-free samples) with the
// joint-limit term, at the board's size.
TEST(Scenario, DefaultConfigurationMatchesHostHash) {
  const scenario::ReplayResult r = default_profile_replay<scenario::BoardController>();
  std::printf("hash default=%016" PRIx64 "\n", r.hash);
  EXPECT_EQ(r.status, Status::kOk);
  EXPECT_EQ(r.hash, kTask113HashDefault);
  EXPECT_NE(r.hash, kTask113HashJointTerm);
}

// The board's configuration through the control loop under a real camera's
// faults (fault_replay.hpp): latency, lost frames, a hidden point, a jump.
// Every path of the frame predictor runs, the replay never stops the robot,
// and the commands' bits are the host's on every target.
TEST(Scenario, DefaultConfigurationUnderFaultsMatchesHostHash) {
  auto c = std::make_unique<scenario::BoardController>();
  ASSERT_EQ(scenario::configure_ibvs_default(*c, kTask113Target), Status::kOk);
  const afma6::Joints<double> q = scenario::joint_term_reading();
  scenario::PredictionPaths paths;
  const scenario::ReplayResult r = scenario::replay_with_faults(*c, kTask113, kTask113Steps, &q, &paths);
  std::printf("hash default_faults=%016" PRIx64 "\n", r.hash);
  EXPECT_EQ(r.status, Status::kOk);
  EXPECT_EQ(r.hash, kTask113HashDefaultFaults);
  EXPECT_NE(r.hash, kTask113HashDefault);
  EXPECT_GT(paths.late, 20);
  EXPECT_GT(paths.bridged, 5);
  EXPECT_GT(paths.hidden, 10);
  EXPECT_GE(paths.gated, 1);
}

// The same at the paper's K = 100, T = 175 (a partial last block of lanes):
// its own bits, not the 64 x 56 run's.
TEST(Scenario, K100ConfigurationMatchesHostHash) {
  const scenario::ReplayResult r = default_profile_replay<scenario::K100Controller>();
  std::printf("hash k100=%016" PRIx64 "\n", r.hash);
  EXPECT_EQ(r.status, Status::kOk);
  EXPECT_EQ(r.hash, kTask113HashK100);
  EXPECT_NE(r.hash, kTask113HashDefault);
}

// Every other MPPI model (IBVS CASE #1-#3, 3DVS, PBVS with each visibility
// variant) replayed on this target gives the host's bits: their lane kernels
// are vectorized differently on each architecture. The hashes must differ
// from each other and from CASE #0's, so that no model is hashing a constant.
// When the sweep was added, the table's hashes were also computed with the
// scalar IBVS CASE #2/#3 and PBVS kernels of a1b8f70 (before they were
// vectorized): the same values.
TEST(Scenario, EverySchemeMatchesHostHash) {
  static_assert(std::size(kTask113HashSweep) == scenario::kSweepSchemes, "regenerate task113.inc");
  std::set<std::uint64_t> seen = {kTask113HashEmbedded};
  for (int i = 0; i < scenario::kSweepSchemes; ++i) {
    const auto s = static_cast<scenario::SweepScheme>(i);
    const scenario::ReplayResult r =
        scenario::with_sweep_model(s, kTask113Target, [](const auto& m, const mppi::MppiParams& p) {
          using Model = std::decay_t<decltype(m)>;
          auto c = std::make_unique<scenario::SweepController<Model>>();
          return scenario::replay_sweep_model(*c, m, p, kTask113, kTask113Steps, [] { return std::uint64_t{0}; });
        });
    std::printf("hash %s=%016" PRIx64 "\n", scenario::sweep_name(s), r.hash);
    EXPECT_EQ(r.status, Status::kOk) << scenario::sweep_name(s);
    EXPECT_EQ(r.steps, kTask113Steps);
    EXPECT_EQ(r.hash, kTask113HashSweep[i]) << scenario::sweep_name(s);
    EXPECT_TRUE(seen.insert(r.hash).second) << scenario::sweep_name(s) << " repeats another model's hash";
  }
}

TEST(Scenario, HashSeesEveryBit) {
  scenario::Fnv1a a, b;
  const float x = 0.25f, y = std::nextafter(0.25f, 1.0f);
  a.add(&x, sizeof x);
  b.add(&y, sizeof y);
  EXPECT_NE(a.h, b.h);
}
