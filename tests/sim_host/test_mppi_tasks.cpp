// MPPI schemes in the simulated world: the control bounds hold over a whole
// episode, unconstrained MPPI-PBVS loses a point on task #15 where eq. 17
// keeps them all, and the episode is bit-identical across runs and threads.
#include <gtest/gtest.h>

#include <cstring>

#include "mppi_vs/sim/episode.hpp"
#include "sim_test_support.hpp"

using namespace mppi_vs;
using namespace mppi_vs::sim;

namespace {
const double kTask45[6] = {0.115, -0.197, -1.311, 1.67, -19.58, -109.34};
const double kTask15[6] = {0.74, 0.29, -1.13, 38.69, -11.09, -95.65};

TaskSpec mppi_task(Scheme s, const double (&p)[6], int K, int T, double duration) {
  TaskSpec t;
  t.scheme = s;
  t.oMc_init = pose_from_paper(p[0], p[1], p[2], p[3], p[4], p[5]);
  t.oMc_desired = paper_desired_pose_1<double>();
  t.duration_s = duration;
  t.mppi.samples = K;
  t.mppi.horizon = T;
  t.mppi.threads = 2;
  apply_profile(Profile::kPaper, t.mppi);
  return t;
}

using test::run_task;
}  // namespace

TEST(MppiTasks, ControlBoundsHoldOnEveryStep) {
  for (const auto smoothing : {mppi::Smoothing::kNone, mppi::Smoothing::kSavitzkyGolay9}) {
    TaskSpec t = mppi_task(Scheme::kMppiIbvs, kTask45, 128, 64, 10.0);
    t.mppi.v_max = 0.5;
    t.mppi.w_max = 0.3;
    t.mppi.smoothing = smoothing;
    t.mppi.sigma_u = Vec6<double>::Constant(0.5);  // wide exploration: the sequence runs into the bounds
    std::vector<TrajectorySample> traj;
    run_task(t, &traj);
    ASSERT_EQ(traj.size(), 500u);
    float closest = 0.0f;  // largest |v_i| / bound_i: the bounds are pressed, not idle
    for (const auto& s : traj)
      for (int j = 0; j < 6; ++j) {
        const float bound = j < 3 ? 0.5f : 0.3f;  // the controller's bounds are floats
        const float v = static_cast<float>(s.v_c(j));
        ASSERT_LE(std::abs(v), bound) << "t=" << s.t << " component " << j;
        closest = std::max(closest, std::abs(v) / bound);
      }
    EXPECT_GE(closest, smoothing == mppi::Smoothing::kNone ? 1.0f : 0.95f);
  }
}

TEST(MppiTasks, TheTemperatureUsedIsReportedFixedOrAdaptive) {
  // The paper profile weighs with lambda itself (Table I's 100); the default
  // one chooses the temperature each period for its ESS target, so it moves,
  // inside [lambda_min, lambda_max].
  TaskSpec t = mppi_task(Scheme::kMppiIbvs, kTask45, 32, 20, 1.0);
  const EpisodeResult fixed = run_task(t);
  ASSERT_TRUE(fixed.temperature.has_value());
  EXPECT_EQ(fixed.temperature->min, 100.0);
  EXPECT_EQ(fixed.temperature->max, 100.0);
  apply_profile(Profile::kDefault, t.mppi);
  const EpisodeResult adaptive = run_task(t);
  ASSERT_TRUE(adaptive.temperature.has_value());
  EXPECT_LT(adaptive.temperature->min, adaptive.temperature->max);
  EXPECT_LE(adaptive.temperature->min, adaptive.temperature->median);
  EXPECT_LE(adaptive.temperature->median, adaptive.temperature->max);
  EXPECT_GE(adaptive.temperature->min, static_cast<double>(static_cast<float>(t.mppi.lambda_min)));
  EXPECT_LE(adaptive.temperature->max, static_cast<double>(static_cast<float>(t.mppi.lambda_max)));
}

TEST(MppiTasks, UnconstrainedPbvsLosesAPointWhereEq17KeepsThem) {
  TaskSpec none = mppi_task(Scheme::kMppiPbvs, kTask15, 2000, 175, 8.0);
  const EpisodeResult lost = run_task(none);
  EXPECT_TRUE(lost.p_out);
  TaskSpec eq17 = none;
  eq17.mppi.visibility = mppi::PbvsVisibility::kEq17;
  std::vector<TrajectorySample> traj;
  const EpisodeResult kept = run_task(eq17, &traj);
  EXPECT_FALSE(kept.p_out);
  ASSERT_FALSE(traj.empty());
  EXPECT_LT(traj.back().feature_error, 0.5 * traj.front().feature_error);  // and it makes progress
}

TEST(MppiTasks, EpisodeIsBitIdenticalAcrossRunsAndThreadCounts) {
  TaskSpec t = mppi_task(Scheme::kMppiIbvs, kTask15, 128, 64, 4.0);
  t.mppi.threads = 1;
  std::vector<TrajectorySample> a, b, c;
  run_task(t, &a);
  run_task(t, &b);
  t.mppi.threads = 2;
  run_task(t, &c);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  // Bit-identical, on purpose: value equality would let -0 == +0 pass.
  // NOLINTBEGIN(bugprone-suspicious-memory-comparison)
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(std::memcmp(a[k].v_c.data(), b[k].v_c.data(), sizeof(double) * 6), 0) << k;
    EXPECT_EQ(std::memcmp(a[k].v_c.data(), c[k].v_c.data(), sizeof(double) * 6), 0) << k;
  }
  // NOLINTEND(bugprone-suspicious-memory-comparison)
}
