// The campaign's early stop does not change outcomes: the same episodes run
// to their full duration and with early stop get the same class (success,
// p_out, r_jl, r_lm) and the same convergence time.
#include <gtest/gtest.h>

#include <string>

#include "mppi_vs/sim/campaign.hpp"

namespace mppi_vs::sim {
namespace {

TEST(EarlyStop, ClassicalEpisodesKeepTheirOutcome) {
  std::vector<CampaignTest> tests;
  std::vector<CampaignPose> poses;
  std::string err;
  const std::string data = MPPI_VS_CAMPAIGN_DATA;
  ASSERT_TRUE(load_tests(data + "/tests.csv", "", tests, err)) << err;
  ASSERT_TRUE(load_poses(data + "/poses.csv", poses, err)) << err;
  int early_goal = 0, early_limit = 0;
  for (int test : {6, 20, 24}) {  // C-IBVS, C-3DVS, C-PBVS: 60 s each
    for (int pose = 1; pose <= 16; ++pose) {
      TaskSpec spec = tests[static_cast<size_t>(test - 1)].spec;
      spec.oMc_init = poses[static_cast<size_t>(pose - 1)].oMc;
      const auto full = run_episode(spec, nullptr, &err);
      spec.early_stop = true;
      const auto early = run_episode(spec, nullptr, &err);
      ASSERT_TRUE(full && early) << err;
      EXPECT_STREQ(full->failure, early->failure) << "test " << test << " pose " << pose;
      EXPECT_EQ(full->convergence_time_s, early->convergence_time_s) << "test " << test << " pose " << pose;
      EXPECT_FALSE(full->stopped_early);
      if (early->stopped_early) {
        EXPECT_LT(early->steps, full->steps);
        early_goal += early->success;
        early_limit += early->r_jl;
      }
    }
  }
  // Both rules were exercised (else this test would show nothing).
  EXPECT_GT(early_goal, 5);
  EXPECT_GT(early_limit, 1);
}

}  // namespace
}  // namespace mppi_vs::sim
