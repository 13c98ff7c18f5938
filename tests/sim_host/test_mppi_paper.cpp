// The paper's own parameters (Table I: K = 2000, T = 175,
// Sigma_u read as standard deviations with R = lambda/2 inv(diag(s)), the
// simulator's default): MPPI-IBVS CASE #0 converges on task #113, MPPI-PBVS
// with eq. 17 on task #15, and with Z_max = 1.1 m MPPI-IBVS converges on the
// pure 155 deg rotation on which C-IBVS stops on the q2 limit; MPPI-IBVS
// CASE #0 converges on #15 too with antithetic pairs and the joint-limit
// term (the last two tests, which say why). Early stop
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
  apply_profile(Profile::kPaper, t.mppi);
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

// The #15 acceptance point at Table I's numbers (lambda 100, K 2000, T 175,
// Sigma_u, nu, Q: none changed), with two choices the paper leaves open: the
// noise drawn in antithetic pairs (du, -du), each du still N(0, Sigma_u),
// and the joint-limit term, the 3D constraint the paper proposes for its
// R_JL cases. With the term alone the pose hovers 1-7 mm from the goal along
// the t_x / w_y ambiguity (last test); the pairs cancel the first-order
// noise of the weighted mean, and the pose then closes in with a time
// constant of about 30 s. Measured with mppi_vs_sim (seed 1): 0.6 px at
// 79.5 s, the R_LM test met from 110.3 s; seeds 2-6 reach 0.6 px at
// 78.3-79.1 s and are 3.8-3.9 mm from the goal at 120 s.
TEST(MppiPaper, IbvsCase0ConvergesOnTask15WithAntitheticPairsAndTheJointTerm) {
  TaskSpec t = paper_mppi(Scheme::kMppiIbvs, pose_from_paper(0.74, 0.29, -1.13, 38.69, -11.09, -95.65), 150.0);
  t.mppi.antithetic = true;
  t.mppi.joint_limit_term = true;
  const auto r = run_task(t);
  EXPECT_TRUE(r.success) << r.failure << " " << r.final_translation_error_m;
  EXPECT_TRUE(r.stopped_early);  // the goal held for 3 s before 150 s
  EXPECT_FALSE(r.p_out);
  EXPECT_EQ(r.joint_limit_stop_steps, 0);
  ASSERT_TRUE(r.convergence_time_s.has_value());
  EXPECT_LT(*r.convergence_time_s, 100.0);
}

// The same configuration on #113 (measured: 0.6 px at 34.6 s, seed 1).
TEST(MppiPaper, IbvsCase0WithAntitheticPairsAndTheJointTermConvergesOnTask113) {
  TaskSpec t = paper_mppi(Scheme::kMppiIbvs, pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15), 60.0);
  t.mppi.antithetic = true;
  t.mppi.joint_limit_term = true;
  const auto r = run_task(t);
  EXPECT_TRUE(r.success) << r.failure << " " << r.final_translation_error_m;
  EXPECT_FALSE(r.p_out);
  EXPECT_EQ(r.joint_limit_stop_steps, 0);
  ASSERT_TRUE(r.convergence_time_s.has_value());
  EXPECT_LT(*r.convergence_time_s, 50.0);
}
