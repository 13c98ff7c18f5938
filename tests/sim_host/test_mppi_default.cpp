// The default profile (MppiSpec's defaults: Table I plus antithetic pairs,
// the noise-free samples, the joint-limit term, the adaptive temperature and
// the C-IBVS ancillary proposal) on the paper's tasks #113 and #15, whole
// 90 s campaign episodes at K = 2000, T = 175: it succeeds, converges on
// #113 no later than the paper's 19.8 s, never stops on a joint limit, and
// its command settles: over the last 10 s the RMS of each translational
// component is at most 2 mm/s and of each rotational one 0.01 rad/s (the
// paper profile jitters at about +-0.01 m/s there).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mppi_vs/sim/cli.hpp"
#include "mppi_vs/sim/episode.hpp"
#include "sim_test_support.hpp"

using namespace mppi_vs;
using namespace mppi_vs::sim;

namespace {

TaskSpec default_mppi(const Pose<double>& oMc_init) {
  TaskSpec t;  // the default profile, by construction
  t.scheme = Scheme::kMppiIbvs;
  t.oMc_init = oMc_init;
  t.oMc_desired = paper_desired_pose_1<double>();
  t.duration_s = 90.0;
  t.mppi.threads = 2;
  return t;
}

// RMS of each twist component over the samples with t > t_from [m/s, rad/s].
Vec6<double> rms_after(const std::vector<TrajectorySample>& traj, double t_from) {
  Vec6<double> sum = Vec6<double>::Zero();
  int n = 0;
  for (const auto& s : traj)
    if (s.t > t_from) {
      sum += s.v_c.cwiseProduct(s.v_c);
      ++n;
    }
  return n > 0 ? Vec6<double>((sum / n).cwiseSqrt()) : Vec6<double>::Constant(1e9);
}

void expect_settled_success(const TaskSpec& t, double max_convergence_s) {
  std::vector<TrajectorySample> traj;
  const EpisodeResult r = test::run_task(t, &traj);
  EXPECT_TRUE(r.success) << r.failure << " " << r.final_translation_error_m;
  EXPECT_EQ(r.joint_limit_stop_steps, 0);
  ASSERT_TRUE(r.convergence_time_s.has_value());
  EXPECT_LE(*r.convergence_time_s, max_convergence_s);
  ASSERT_FALSE(traj.empty());
  EXPECT_GE(traj.back().t, 89.9);  // the whole episode, no early stop
  const Vec6<double> rms = rms_after(traj, traj.back().t - 10.0);
  for (int j = 0; j < 3; ++j) EXPECT_LE(rms(j), 2e-3) << "v" << j;
  for (int j = 3; j < 6; ++j) EXPECT_LE(rms(j), 1e-2) << "w" << j - 3;
}

}  // namespace

TEST(MppiDefault, IbvsConvergesOnTask113WithinThePapersTimeAndSettles) {
  expect_settled_success(default_mppi(pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15)), 19.8);
}

TEST(MppiDefault, IbvsConvergesOnTask15OffTheJointLimitsAndSettles) {
  expect_settled_success(default_mppi(pose_from_paper(0.74, 0.29, -1.13, 38.69, -11.09, -95.65)), 60.0);
}

// The profiles through the campaign's flag parser: paper turns every mechanism
// beyond Table I off, default turns them on; --profile applies first wherever
// it stands (the last one wins), and a switch overrides it.
TEST(Profiles, PaperTurnsEveryMechanismOffAndASwitchOverridesIt) {
  const auto parse = [](const std::vector<std::string>& flags) {
    CliOptions o;
    std::string err;
    EXPECT_TRUE(apply_task_flags(flags, o, err)) << err;
    return o.spec.mppi;
  };
  const MppiSpec paper = parse({"--image-term", "--profile", "paper"});
  EXPECT_TRUE(paper.image_term);  // the switch, although it stands first
  EXPECT_FALSE(paper.joint_limit_term);
  EXPECT_FALSE(paper.antithetic);
  EXPECT_FALSE(paper.keep_nominal_sample);
  EXPECT_EQ(paper.ess_fraction, 0.0);
  EXPECT_EQ(paper.ancillary_fraction, 0.0);
  const MppiSpec def = parse({"--profile", "paper", "--no-joint-limit-term", "--profile", "default"});
  EXPECT_TRUE(def.image_term);
  EXPECT_FALSE(def.joint_limit_term);
  EXPECT_TRUE(def.antithetic);
  EXPECT_TRUE(def.keep_nominal_sample);
  EXPECT_GT(def.ess_fraction, 0.0);
  EXPECT_GT(def.ancillary_fraction, 0.0);
}
