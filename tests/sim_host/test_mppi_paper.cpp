// Issue 3's acceptance at the paper's parameters (Table I: K = 2000, T = 175,
// Sigma_u read as standard deviations with R = lambda/2 inv(diag(s)), the
// simulator's default): MPPI-IBVS CASE #0 converges on task #113, MPPI-PBVS
// with eq. 17 on task #15, and with Z_max = 1.1 m MPPI-IBVS converges on the
// pure 155 deg rotation on which C-IBVS stops on the q2 limit. Early stop
// (goal held for a few seconds) keeps the runs short; success is the paper's:
// no point out, final pose within the R_LM thresholds.
#include <gtest/gtest.h>

#include "mppi_vs/sim/episode.hpp"
#include "sim_test_support.hpp"

using namespace mppi_vs;
using namespace mppi_vs::sim;

namespace {

TaskSpec paper_mppi(Scheme s, const Pose<double>& oMc_init, double duration) {
  TaskSpec t;
  t.scheme = s;
  t.oMc_init = oMc_init;
  t.oMc_desired = paper_desired_pose_1<double>();
  t.duration_s = duration;
  t.mppi.threads = 2;
  t.early_stop = true;
  t.early_stop_hold_s = 3.0;
  return t;
}

using test::run_task;

}  // namespace

TEST(MppiPaper, IbvsCase0ConvergesOnTask113) {
  const auto r =
      run_task(paper_mppi(Scheme::kMppiIbvs, pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15), 60.0));
  EXPECT_TRUE(r.success) << r.failure << " " << r.final_translation_error_m;
  ASSERT_TRUE(r.convergence_time_s.has_value());
  EXPECT_LT(*r.convergence_time_s, 50.0);  // measured 34.6 s; the paper: 19.8 s
  EXPECT_EQ(r.joint_limit_stop_steps, 0);
}

TEST(MppiPaper, PbvsEq17ConvergesOnTask15WithNoPointOut) {
  TaskSpec t = paper_mppi(Scheme::kMppiPbvs, pose_from_paper(0.74, 0.29, -1.13, 38.69, -11.09, -95.65), 20.0);
  t.mppi.visibility = mppi::PbvsVisibility::kEq17;
  const auto r = run_task(t);
  EXPECT_TRUE(r.success) << r.failure;
  EXPECT_FALSE(r.p_out);
  ASSERT_TRUE(r.convergence_time_s.has_value());
  EXPECT_LT(*r.convergence_time_s, 12.0);  // measured 8.2 s; the paper: 9.44 s
}

TEST(MppiPaper, ZmaxLetsIbvsConvergeOnThe155DegRotationWhereClassicalStops) {
  const Pose<double> rotated = pose_from_paper(0.0, 0.0, -0.75, 0.0, 0.0, 155.0);
  TaskSpec classical = paper_mppi(Scheme::kClassicalIbvs, rotated, 20.0);
  classical.early_stop = false;
  const auto c = run_task(classical);
  EXPECT_TRUE(c.r_jl);  // the camera retreats onto the q2 (z) limit

  TaskSpec t = paper_mppi(Scheme::kMppiIbvs, rotated, 90.0);
  t.mppi.z_max = 1.1;
  const auto r = run_task(t);
  EXPECT_TRUE(r.success) << r.failure;
  EXPECT_EQ(r.joint_limit_stop_steps, 0);
}

// Task #15 at the paper's parameters: plain MPPI-IBVS drives q1 onto its
// limit within 3 s (and stays there); with the joint-limit term (not in the
// paper's tests; its Sec. IV-C proposes it) the robot stays off every limit
// and the feature error falls from 381 px to a few pixels in 20 s (measured
// 6.1 px; reaching 0.6 px takes 67.5 s, mppi_vs_sim --joint-limit-term).
TEST(MppiPaper, JointLimitTermKeepsIbvsOffTheLimitsOnTask15) {
  const Pose<double> task15 = pose_from_paper(0.74, 0.29, -1.13, 38.69, -11.09, -95.65);
  TaskSpec plain = paper_mppi(Scheme::kMppiIbvs, task15, 5.0);
  plain.early_stop = false;
  const auto p = run_task(plain);
  EXPECT_GT(p.joint_limit_stop_steps, 0);

  TaskSpec t = paper_mppi(Scheme::kMppiIbvs, task15, 20.0);
  t.mppi.joint_limit_term = true;
  const auto r = run_task(t);
  EXPECT_EQ(r.joint_limit_stop_steps, 0);
  EXPECT_FALSE(r.p_out);
  EXPECT_LT(r.final_feature_error, 15.0);
}
