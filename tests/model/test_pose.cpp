// SE(3) and theta-u against an independent reference: the matrix exponential
// of the twist by Taylor series, and finite differences.
#include <gtest/gtest.h>

#include "mppi_vs/model/pose.hpp"
#include "test_support.hpp"

using namespace mppi_vs;

namespace {
Mat3<double> rotation_reference(const Vec3<double>& tu) { return test::matrix_exp<3>(skew(tu)); }
}  // namespace

TEST(ThetaU, ExpMatchesMatrixExponential) {
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3<double> axis = Vec3<double>(u(gen), u(gen), u(gen)).normalized();
    for (double theta : {0.0, 1e-9, 1e-5, 0.3, 2.0, 3.1, M_PI - 1e-7, M_PI}) {
      const Vec3<double> tu = theta * axis;
      EXPECT_LT((rotation_from_thetau(tu) - rotation_reference(tu)).norm(), 1e-13) << theta;
    }
  }
}

TEST(ThetaU, LogRoundTripIncludingNearZeroAndPi) {
  std::mt19937 gen(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3<double> axis = Vec3<double>(u(gen), u(gen), u(gen)).normalized();
    for (double theta : {0.0, 1e-12, 1e-7, 1e-3, 0.5, 1.5, 1.6, 2.5, 3.0, M_PI - 1e-4, M_PI - 1e-8}) {
      const Vec3<double> tu = theta * axis;
      const Vec3<double> back = thetau_from_rotation(rotation_reference(tu));
      EXPECT_LT((back - tu).norm(), 1e-9 + 1e-12 / std::max(M_PI - theta, 1e-12)) << theta;
    }
    // At exactly pi the sign of the axis is not defined: compare rotations.
    const Vec3<double> back = thetau_from_rotation(rotation_reference(M_PI * axis));
    EXPECT_NEAR(back.norm(), M_PI, 1e-12);
    EXPECT_LT((rotation_reference(back) - rotation_reference(M_PI * axis)).norm(), 1e-12);
  }
}

TEST(ThetaU, FloatRoundTrip) {
  for (double theta : {0.0, 1e-6, 1e-2, 1.0, 3.0}) {
    const Vec3<float> tu = (theta * Vec3<double>(0.48, -0.6, 0.64)).cast<float>();
    EXPECT_LT((thetau_from_rotation(rotation_from_thetau(tu)) - tu).norm(), 2e-6f) << theta;
  }
}

TEST(Se3, ExpMatchesTwistMatrixExponential) {
  std::mt19937 gen(3);
  for (int i = 0; i < 200; ++i) {
    const Vec6<double> xi = test::random_twist(gen) * (i % 2 ? 3.0 : 1e-6);
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    A.topLeftCorner<3, 3>() = skew(Vec3<double>(xi.tail<3>()));
    A.topRightCorner<3, 1>() = xi.head<3>();
    const Eigen::Matrix4d ref = test::matrix_exp<4>(A * 0.7);
    const Pose<double> M = se3_exp(xi, 0.7);
    EXPECT_LT((M.R - ref.topLeftCorner<3, 3>()).norm(), 1e-12);
    EXPECT_LT((M.t - ref.topRightCorner<3, 1>()).norm(), 1e-12);
  }
}

TEST(Se3, ComposeAndInverse) {
  std::mt19937 gen(4);
  const Pose<double> a = test::random_camera_pose(gen), b = test::random_camera_pose(gen);
  const Vec3<double> p(0.3, -0.2, 0.9);
  EXPECT_LT(((a * b).apply(p) - a.apply(b.apply(p))).norm(), 1e-14);
  EXPECT_LT(((a * a.inverse()).t).norm(), 1e-14);
  EXPECT_LT(((a * a.inverse()).R - Mat3<double>::Identity()).norm(), 1e-14);
}

TEST(ThetaU, InteractionMatchesFiniteDifference) {
  // theta-u of aRb while frame b rotates with w (in b): R(t) = R exp([w t]x).
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = 1e-6;
  for (int i = 0; i < 200; ++i) {
    const Vec3<double> tu =
        Vec3<double>(u(gen), u(gen), u(gen)).normalized() * (i == 0 ? 1e-9 : 3.0 * std::abs(u(gen)));
    const Vec3<double> w(u(gen), u(gen), u(gen));
    const Mat3<double> R = rotation_from_thetau(tu);
    const Vec3<double> fd = (thetau_from_rotation<double>(R * rotation_from_thetau<double>(w * h)) -
                             thetau_from_rotation<double>(R * rotation_from_thetau<double>(-w * h))) /
                            (2 * h);
    const Vec3<double> an = interaction_thetau(tu) * w;
    EXPECT_LT((fd - an).norm(), 1e-6 * std::max(1.0, an.norm())) << tu.norm();
  }
}
