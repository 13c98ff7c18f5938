// Every interaction matrix against a central finite difference of the true
// motion: move the camera by the exact SE(3) exponential of a twist,
// re-express / reproject, differentiate. 1e-6 relative in double.
#include <gtest/gtest.h>

#include "mppi_vs/model/interaction.hpp"
#include "mppi_vs/model/scene.hpp"
#include "test_support.hpp"

using namespace mppi_vs;

namespace {
constexpr double kH = 1e-6;
constexpr double kRelTol = 1e-6;

// The point cP seen from the camera after moving with xi for time t.
Vec3<double> moved(const Vec3<double>& cP, const Vec6<double>& xi, double t) {
  return se3_exp(xi, t).inverse().apply(cP);
}

double rel_err(const Eigen::VectorXd& fd, const Eigen::VectorXd& an) {
  return (fd - an).norm() / std::max(an.norm(), 1e-12);
}
}  // namespace

TEST(Interaction, PixelPointMatchesFiniteDifference) {
  std::mt19937 gen(11);
  const auto cam = CameraIntrinsics<double>::paper().with_errors(0.3, -0.2, 0.2, -0.15, 0.15);  // fu != fv
  for (int i = 0; i < 300; ++i) {
    const Pose<double> cMo = test::random_camera_pose(gen).inverse();
    const Vec6<double> xi = test::random_twist(gen);
    for (const Vec3<double>& oP : paper_object_points<double>()) {
      const Vec3<double> cP = cMo.apply(oP);
      ASSERT_GT(cP(2), 0.0);
      const Vec2<double> fd = (cam.project(moved(cP, xi, kH)) - cam.project(moved(cP, xi, -kH))) / (2 * kH);
      const Vec2<double> an = interaction_point_pixel(cam.project(cP), cP(2), cam) * xi;
      EXPECT_LT(rel_err(fd, an), kRelTol);
    }
  }
}

TEST(Interaction, Point3dMatchesFiniteDifference) {
  std::mt19937 gen(12);
  for (int i = 0; i < 300; ++i) {
    const Pose<double> cMo = test::random_camera_pose(gen).inverse();
    const Vec6<double> xi = test::random_twist(gen);
    const Vec3<double> cP = cMo.apply(paper_object_points<double>()[static_cast<std::size_t>(i % 4)]);
    const Vec3<double> fd = (moved(cP, xi, kH) - moved(cP, xi, -kH)) / (2 * kH);
    EXPECT_LT(rel_err(fd, interaction_point_3d(cP) * xi), kRelTol);
  }
}

TEST(Interaction, PbvsMatchesFiniteDifference) {
  // s = (c*t_c, theta-u of c*R_c) while the camera moves: c*Mc(t) = c*Mc exp(xi t).
  std::mt19937 gen(13);
  auto features = [](const Pose<double>& cdMc) {
    Vec6<double> s;
    s << cdMc.t, thetau_from_rotation(cdMc.R);
    return s;
  };
  for (int i = 0; i < 300; ++i) {
    const Pose<double> cdMc = test::random_camera_pose(gen);
    const Vec6<double> xi = test::random_twist(gen);
    const Vec6<double> fd = (features(cdMc * se3_exp(xi, kH)) - features(cdMc * se3_exp(xi, -kH))) / (2 * kH);
    EXPECT_LT(rel_err(fd, interaction_pbvs(cdMc) * xi), kRelTol);
  }
}

TEST(Camera, PixelNormalizedRoundTripAndPaperDesiredFeatures) {
  const auto cam = CameraIntrinsics<double>::paper();
  const Vec2<double> uv(123.4, 456.7);
  EXPECT_LT((cam.pixel_from_normalized(cam.normalized_from_pixel(uv)) - uv).norm(), 1e-12);
  // oPc1*: P1..P4 project at (208,128), (432,128), (432,352), (208,352) (paper-protocol.md).
  const Pose<double> cdMo = paper_desired_pose_1<double>().inverse();
  const double expected[4][2] = {{208, 128}, {432, 128}, {432, 352}, {208, 352}};
  for (int i = 0; i < 4; ++i) {
    const Vec2<double> p = cam.project(cdMo.apply(paper_object_points<double>()[static_cast<std::size_t>(i)]));
    EXPECT_NEAR(p(0), expected[i][0], 1e-9);
    EXPECT_NEAR(p(1), expected[i][1], 1e-9);
  }
}

TEST(Camera, CalibrationErrorsOfTest17) {
  const auto c = CameraIntrinsics<double>::paper().with_errors(0.3, -0.2, 0.2, -0.15, 0.15);
  EXPECT_NEAR(c.fu, 1365.0, 1e-9);
  EXPECT_NEAR(c.fv, 910.0, 1e-9);
  EXPECT_NEAR(c.u0, 272.0, 1e-9);
  EXPECT_NEAR(c.v0, 276.0, 1e-9);
}
