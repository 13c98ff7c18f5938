// The simulated Afma6: the executed camera motion is the commanded twist, the
// twist saturation scales, and the joint-limit stop behaves as afma6.md says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mppi_vs/model/scene.hpp"
#include "mppi_vs/sim/robot_sim.hpp"

using namespace mppi_vs;
using namespace mppi_vs::sim;

namespace {
RobotSim robot_at(const Pose<double>& oMc) {
  RobotSim r;
  EXPECT_TRUE(r.set_camera_pose(oMc));
  return r;
}
}  // namespace

TEST(RobotSim, SetCameraPosePlacesTheCamera) {
  const Pose<double> oMc = pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15);
  const RobotSim r = robot_at(oMc);
  EXPECT_LT((r.camera_pose().t - oMc.t).norm(), 1e-12);
  EXPECT_LT((r.camera_pose().R - oMc.R).norm(), 1e-12);
}

TEST(RobotSim, ExecutedMotionIsTheCommandedTwist) {
  // One Euler step in joint space moves the camera by exp(v dt) up to O(dt^2).
  const Pose<double> oMc = pose_from_paper(0.1, -0.2, -1.0, 10.0, -15.0, 40.0);
  Vec6<double> v;
  v << 0.05, -0.04, 0.03, 0.1, -0.2, 0.15;
  for (double dt : {0.02, 0.002}) {
    RobotSim r = robot_at(oMc);
    r.step(v, dt);
    const Pose<double> want = oMc * se3_exp(v, dt);
    const Pose<double> got = r.camera_pose();
    EXPECT_LT((got.t - want.t).norm(), 0.5 * dt * dt) << dt;
    EXPECT_LT((got.R - want.R).norm(), 1.0 * dt * dt) << dt;
    EXPECT_LT((r.applied_camera_twist() - v).norm(), 1e-9);
  }
}

TEST(RobotSim, TwistSaturationScalesTheWholeTwist) {
  RobotSim r = robot_at(pose_from_paper(0.0, 0.0, -1.0, 0.0, 0.0, 0.0));
  Vec6<double> v;
  v << 1.0, 0.5, 0.0, 0.0, 0.0, 0.7;  // 5x over the 0.2 m/s bound
  r.step(v, 0.02);
  EXPECT_LT((r.applied_camera_twist() - v * 0.2).norm(), 1e-9);
}

TEST(RobotSim, JointLimitLandsThenStopsAllJointsThenResumes) {
  RobotSim r = robot_at(pose_from_paper(0.05, 0.0, -1.45, 0.0, 0.0, 10.0));  // near the q2 minimum
  const double q2_min = r.params().limits.q_min(2);
  Vec6<double> retreat;
  retreat << 0.0, 0.0, -0.2, 0.0, 0.0, 0.3;  // backwards along the optical axis, and a spin
  bool landed = false;
  for (int k = 0; k < 100 && !landed; ++k) landed = r.step(retreat, 0.02).hit_limit;
  ASSERT_TRUE(landed);
  EXPECT_EQ(r.joints()(2), q2_min);
  const auto q_on_limit = r.joints();
  const RobotStepReport stop = r.step(retreat, 0.02);
  EXPECT_TRUE(stop.joint_limit_stop);
  EXPECT_EQ(stop.limit_joint, 2);
  EXPECT_EQ(r.joints(), q_on_limit);  // every joint stopped, the spin too
  EXPECT_EQ(r.applied_camera_twist().norm(), 0.0);
  Vec6<double> approach = -retreat;
  EXPECT_FALSE(r.step(approach, 0.02).joint_limit_stop);
  EXPECT_GT(r.joints()(2), q2_min);
}

// --actuator-lag: the executed twist's step response is the first-order
// closed form u (1 - exp(-t / tau)); --accel-max: a ramp of A dt per period.
TEST(RobotSim, TheLaggedRobotFollowsTheFirstOrderClosedForm) {
  const Pose<double> oMc = pose_from_paper(0.1, -0.2, -1.0, 10.0, -15.0, 40.0);
  Vec6<double> u;
  u << 0.05, -0.04, 0.03, 0.1, -0.2, 0.15;
  RobotSimParams p;
  p.lag_s = 0.1;
  RobotSim lagged(p);
  ASSERT_TRUE(lagged.set_camera_pose(oMc));
  for (int n = 1; n <= 25; ++n) {
    lagged.step(u, 0.02);
    const Vec6<double> want = u * (1.0 - std::exp(-n * 0.02 / 0.1));
    EXPECT_LT((lagged.applied_camera_twist() - want).norm(), 1e-9) << n;
  }
  p.lag_s = 0.0;
  p.accel_v = 0.5;  // 0.01 m/s per 20 ms period
  p.accel_w = 2.0;  // 0.04 rad/s per period
  RobotSim bounded(p);
  ASSERT_TRUE(bounded.set_camera_pose(oMc));
  for (int n = 1; n <= 6; ++n) {
    bounded.step(u, 0.02);
    const Vec6<double> v = bounded.applied_camera_twist();
    EXPECT_NEAR(v(0), std::min(0.05, 0.01 * n), 1e-9) << n;
    EXPECT_NEAR(v(1), -std::min(0.04, 0.01 * n), 1e-9) << n;
    EXPECT_NEAR(v(4), -std::min(0.2, 0.04 * n), 1e-9) << n;
  }
}
