// The classical controllers on the paper's example tasks tell the story of
// afma6.md: C-IBVS converges on #113, hits the q2 limit on #45 and on the
// 155 deg rotation (camera retreat); C-PBVS converges on #113, #45 and #15.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mppi_vs/sim/episode.hpp"
#include "sim_test_support.hpp"

using namespace mppi_vs;
using namespace mppi_vs::sim;

namespace {
const double kTask113[6] = {0.44, -0.23, -1.35, 10.95, -20.48, -50.15};
const double kTask45[6] = {0.115, -0.197, -1.311, 1.67, -19.58, -109.34};
const double kTask15[6] = {0.74, 0.29, -1.13, 38.69, -11.09, -95.65};

TaskSpec task(Scheme s, const double (&p)[6]) {
  TaskSpec t;
  t.scheme = s;
  t.lambda = 0.5;
  t.l_case = InteractionCase::kCurrent;
  t.oMc_init = pose_from_paper(p[0], p[1], p[2], p[3], p[4], p[5]);
  t.oMc_desired = paper_desired_pose_1<double>();
  t.duration_s = 60.0;
  return t;
}

using test::run_task;
}  // namespace

TEST(PaperTasks, CIbvsCase0ConvergesOnTask113) {
  const EpisodeResult r = run_task(task(Scheme::kClassicalIbvs, kTask113));
  EXPECT_TRUE(r.converged);
  ASSERT_TRUE(r.convergence_time_s.has_value());
  EXPECT_LT(*r.convergence_time_s, 60.0);
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.r_jl || r.p_out || r.r_lm);
}

TEST(PaperTasks, CIbvsCase0HitsTheQ2LimitOnTask45) {
  std::vector<TrajectorySample> traj;
  const EpisodeResult r = run_task(task(Scheme::kClassicalIbvs, kTask45), &traj);
  EXPECT_TRUE(r.r_jl);
  EXPECT_FALSE(r.success);
  ASSERT_FALSE(traj.empty());
  EXPECT_EQ(traj.back().q(2), -0.5001);  // stuck on the z minimum
  // afma6.md: the z minimum is reached after 0.66 s.
  double t_stop = -1.0;
  for (const auto& s : traj)
    if (s.joint_limit_stop) {
      t_stop = s.t;
      break;
    }
  EXPECT_NEAR(t_stop, 0.66, 0.1);
}

TEST(PaperTasks, TighterTwistBoundsReachTheClassicalLaw) {
  // --wmax 0.05 on task #45: C-IBVS's first twist, scaled into the Afma6's
  // bounds, is limited by its translation (|v_i| = 0.2 m/s) with |w_i| up to
  // 0.18 rad/s; with the tighter bound the rotation limits it instead, and the
  // law scales into 0.05 rad/s and presses it.
  TaskSpec t = task(Scheme::kClassicalIbvs, kTask45);
  t.mppi.w_max = 0.05;
  t.duration_s = 2.0;
  std::vector<TrajectorySample> traj;
  run_task(t, &traj);
  ASSERT_FALSE(traj.empty());
  float widest = 0.0f;
  for (const auto& s : traj)
    for (int j = 0; j < 6; ++j) {
      const float a = std::abs(static_cast<float>(s.v_c(j)));
      ASSERT_LE(a, j < 3 ? 0.2f : 0.05f) << "t=" << s.t << " component " << j;
      if (j >= 3) widest = std::max(widest, a);
    }
  EXPECT_EQ(widest, 0.05f);
}

TEST(PaperTasks, CPbvsConvergesOnTasks113_45_15) {
  for (const auto* p : {&kTask113, &kTask45, &kTask15}) {
    const EpisodeResult r = run_task(task(Scheme::kClassicalPbvs, *p));
    EXPECT_TRUE(r.converged) << (*p)[0];
    EXPECT_TRUE(r.success) << (*p)[0];
    EXPECT_LT(r.final_translation_error_m, 1e-3);
  }
}

TEST(PaperTasks, CIbvsRetreatsAndStopsOnQ2For155DegRotation) {
  const double rot155[6] = {0.0, 0.0, -0.75, 0.0, 0.0, 155.0};
  std::vector<TrajectorySample> traj;
  const EpisodeResult r = run_task(task(Scheme::kClassicalIbvs, rot155), &traj);
  EXPECT_TRUE(r.r_jl);
  EXPECT_FALSE(r.success);
  ASSERT_FALSE(traj.empty());
  double z_min = 0.0;  // camera z in the object frame: more negative = farther
  for (const auto& s : traj) z_min = std::min(z_min, s.oMc.t(2));
  EXPECT_LT(z_min, -1.2);  // retreated by more than 0.45 m along the optical axis
  EXPECT_EQ(traj.back().q(2), -0.5001);
}

TEST(PaperTasks, UnreachableInitialPoseIsRefused) {
  const double far[6] = {0.0, 0.0, -5.0, 0.0, 0.0, 0.0};
  std::string err;
  EXPECT_FALSE(run_episode(task(Scheme::kClassicalIbvs, far), nullptr, &err).has_value());
  EXPECT_FALSE(err.empty());
}
