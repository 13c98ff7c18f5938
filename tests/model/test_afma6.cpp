// Afma6 kinematics: the reference numbers of afma6.md, FK/IK round trip,
// and eJe against a finite difference of the forward kinematics.
#include <gtest/gtest.h>

#include <random>

#include "mppi_vs/model/afma6.hpp"
#include "mppi_vs/model/scene.hpp"

using namespace mppi_vs;
using afma6::Joints;

namespace {
const auto kLimits = afma6::JointLimits<double>::legacy();

Joints<double> random_joints(std::mt19937& gen, double margin) {
  Joints<double> q;
  for (int j = 0; j < 6; ++j) {
    std::uniform_real_distribution<double> u(kLimits.q_min(j) + margin, kLimits.q_max(j) - margin);
    q(j) = u(gen);
  }
  return q;
}

Pose<double> camera_in_object(const Joints<double>& q) { return afma6::fMo<double>().inverse() * afma6::fMc(q); }
}  // namespace

TEST(Afma6, CameraMountMatchesReferenceNumbers) {
  Mat3<double> eRc_ref;
  eRc_ref << 0.0018, 0.0060, 1, 0.9997, -0.0227, -0.0017, 0.0227, 0.9997, -0.0061;
  EXPECT_LT((afma6::eMc<double>().R - eRc_ref).cwiseAbs().maxCoeff(), 1e-3);
  // At q = 0 the camera frame is almost aligned with the robot frame.
  const Pose<double> f_M_c = afma6::fMc<double>(Joints<double>::Zero());
  EXPECT_LT((f_M_c.R - Mat3<double>::Identity()).cwiseAbs().maxCoeff(), 0.03);
}

TEST(Afma6, Q2MinimumPutsCameraAtTheDocumentedDepth) {
  Joints<double> q = Joints<double>::Zero();
  q(2) = kLimits.q_min(2);
  EXPECT_NEAR(camera_in_object(q).t(2), -1.49, 0.005);  // afma6.md: z = -1.49 m at zero tilt
}

TEST(Afma6, ForwardInverseRoundTrip) {
  std::mt19937 gen(21);
  for (int i = 0; i < 500; ++i) {
    const Joints<double> q = random_joints(gen, 0.02);
    if (std::abs(q(4) - M_PI / 2) < 0.05) continue;  // wrist singularity
    const auto ik = afma6::inverse_kinematics(afma6::fMe(q), q, kLimits);
    ASSERT_TRUE(ik.ok);
    EXPECT_LT((ik.q - q).norm(), 1e-9);
    const Pose<double> back = afma6::fMe(ik.q);
    EXPECT_LT((back.R - afma6::fMe(q).R).norm() + (back.t - afma6::fMe(q).t).norm(), 1e-12);
  }
}

TEST(Afma6, JacobianMatchesFiniteDifferenceOfFk) {
  std::mt19937 gen(22);
  const double h = 1e-6;
  for (int i = 0; i < 200; ++i) {
    const Joints<double> q = random_joints(gen, 0.01);
    const Mat6<double> J = afma6::eJe(q);
    const Pose<double> eMf = afma6::fMe(q).inverse();
    for (int j = 0; j < 6; ++j) {
      Joints<double> dq = Joints<double>::Zero();
      dq(j) = h;
      const Pose<double> plus = eMf * afma6::fMe<double>(q + dq), minus = eMf * afma6::fMe<double>(q - dq);
      Vec6<double> fd;
      fd << (plus.t - minus.t) / (2 * h), (thetau_from_rotation(plus.R) - thetau_from_rotation(minus.R)) / (2 * h);
      EXPECT_LT((fd - J.col(j)).norm(), 1e-7) << "joint " << j;
    }
  }
}

// The twist-to-joint-rate map against the forward kinematics: moving the
// joints by map * v * h moves the camera as the twist v does, fMc exp(v h).
TEST(Afma6, JointRateMapMovesTheCameraByTheTwist) {
  std::mt19937 gen(23);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double h = 1e-6;
  int checked = 0;
  for (int i = 0; i < 200; ++i) {
    const Joints<double> q = random_joints(gen, 0.01);
    if (std::abs(q(4) - kPi<double> / 2) < 0.2) continue;  // away from the wrist singularity
    Vec6<double> v;
    for (int j = 0; j < 6; ++j) v(j) = unit(gen);
    const Joints<double> qdot = afma6::qdot_of_camera_twist(q) * v;
    const Pose<double> moved = afma6::fMc<double>(q + qdot * h);
    const Pose<double> expected = afma6::fMc<double>(q) * se3_exp(v, h);
    const Pose<double> diff = expected.inverse() * moved;
    EXPECT_LT(diff.t.norm() / h, 1e-5) << "pose " << i;
    EXPECT_LT(thetau_from_rotation(diff.R).norm() / h, 1e-5) << "pose " << i;
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(Afma6, PaperTasksAreReachableWithBothLimitSets) {
  const double tasks[5][6] = {{0.44, -0.23, -1.35, 10.95, -20.48, -50.15},
                              {0.115, -0.197, -1.311, 1.67, -19.58, -109.34},
                              {0.74, 0.29, -1.13, 38.69, -11.09, -95.65},
                              {-0.397, 0.001, -0.811, 2.59, 26.59, 60.83},
                              {0.024, 0.038, -0.696, 2.95, 7.45, -133.56}};
  for (const auto& limits : {afma6::JointLimits<double>::legacy(), afma6::JointLimits<double>::visp37()}) {
    for (const auto& t : tasks) {
      const Pose<double> oMc = pose_from_paper(t[0], t[1], t[2], t[3], t[4], t[5]);
      const Pose<double> f_M_e = afma6::fMo<double>() * oMc * afma6::eMc<double>().inverse();
      const auto ik = afma6::inverse_kinematics<double>(f_M_e, Joints<double>::Zero(), limits);
      ASSERT_TRUE(ik.ok) << t[0];
      const Pose<double> back = camera_in_object(ik.q);
      EXPECT_LT((back.t - oMc.t).norm(), 1e-12);
    }
  }
}

TEST(Afma6, RotationAboutOpticalAxisIsBoundedByQ3) {
  // q3 spans +-156.4 deg: a 160 deg rotation about the optical axis from
  // oPc1* has no solution inside the limits, 150 deg has one.
  auto reachable = [](double deg) {
    const Pose<double> oMc = pose_from_paper(0.0, 0.0, -0.75, 0.0, 0.0, deg);
    const Pose<double> f_M_e = afma6::fMo<double>() * oMc * afma6::eMc<double>().inverse();
    return afma6::inverse_kinematics<double>(f_M_e, Joints<double>::Zero(), kLimits).ok;
  };
  EXPECT_TRUE(reachable(150.0));
  EXPECT_TRUE(reachable(-150.0));
  EXPECT_FALSE(reachable(160.0));
}
