// ViSP 3.5 (Debian's libvisp-dev, the library the paper's simulations ran on)
// as an independent oracle for model/: the Afma6 (vpAfma6) and the
// interaction matrices (vpFeaturePoint, vpFeatureTranslation,
// vpFeatureThetaU). Both sides compute in double; the tolerances are a
// thousand times the rounding of the few dozen operations each entry takes
// (about 1e-15 relative), so a wrong sign, axis or constant fails by orders
// of magnitude while our own sin/cos/sqrt (a few ulps from libm's) pass.
#include <gtest/gtest.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/robot/vpAfma6.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/visual_features/vpFeatureThetaU.h>
#include <visp3/visual_features/vpFeatureTranslation.h>

#include <random>

#include "mppi_vs/model/afma6.hpp"
#include "mppi_vs/model/interaction.hpp"
#include "mppi_vs/model/scene.hpp"

using namespace mppi_vs;

namespace {
constexpr double kTol = 1e-12;
constexpr int kTrials = 300;

template <int R, int C>
double max_abs_diff(const Mat<double, R, C>& ours, const vpMatrix& theirs) {
  EXPECT_EQ(static_cast<int>(theirs.getRows()), R);
  EXPECT_EQ(static_cast<int>(theirs.getCols()), C);
  double d = 0.0;
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c)
      d = std::max(d, std::abs(ours(r, c) - theirs[static_cast<unsigned>(r)][static_cast<unsigned>(c)]));
  return d;
}

double max_abs_diff(const Pose<double>& ours, const vpHomogeneousMatrix& theirs) {
  Mat<double, 4, 4> M = Mat<double, 4, 4>::Identity();
  M.topLeftCorner<3, 3>() = ours.R;
  M.topRightCorner<3, 1>() = ours.t;
  vpMatrix T(4, 4);
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) T[r][c] = theirs[r][c];
  return max_abs_diff<4, 4>(M, T);
}

vpColVector to_visp(const afma6::Joints<double>& q) {
  vpColVector v(6);
  for (unsigned j = 0; j < 6; ++j) v[j] = q(static_cast<int>(j));
  return v;
}

vpAfma6 visp_afma6() {
  vpAfma6 robot;
  robot.init();  // the CCMOP tool with its built-in eMc, ViSP 3.5's default
  return robot;
}
}  // namespace

TEST(VispAfma6, ConstantsJointLimitsAndCameraMountAreViSPs) {
  const vpAfma6 robot = visp_afma6();
  const auto limits = afma6::JointLimits<double>::legacy();
  const vpColVector q_min = robot.getJointMin(), q_max = robot.getJointMax();
  for (unsigned j = 0; j < 6; ++j) {
    EXPECT_EQ(limits.q_min(static_cast<int>(j)), q_min[j]) << j;
    EXPECT_EQ(limits.q_max(static_cast<int>(j)), q_max[j]) << j;
  }
  EXPECT_EQ(afma6::kCoupling<double>, robot.getCoupl56());
  EXPECT_EQ(afma6::kOffsetL<double>, robot.getLong56());
  EXPECT_LT(max_abs_diff(afma6::eMc<double>(), robot.get_eMc()), kTol);
}

// fMe, fMc and eJe at random joints over the whole range (limits included).
TEST(VispAfma6, ForwardKinematicsAndJacobianMatchViSPsAtRandomJoints) {
  const vpAfma6 robot = visp_afma6();
  const auto limits = afma6::JointLimits<double>::legacy();
  std::mt19937 gen(25);
  double d_fMe = 0.0, d_fMc = 0.0, d_eJe = 0.0;
  for (int trial = 0; trial < kTrials; ++trial) {
    afma6::Joints<double> q;
    for (int j = 0; j < 6; ++j) q(j) = std::uniform_real_distribution<double>(limits.q_min(j), limits.q_max(j))(gen);
    vpHomogeneousMatrix fMe, fMc;
    vpMatrix eJe;
    robot.get_fMe(to_visp(q), fMe);
    robot.get_fMc(to_visp(q), fMc);
    robot.get_eJe(to_visp(q), eJe);
    d_fMe = std::max(d_fMe, max_abs_diff(afma6::fMe(q), fMe));
    d_fMc = std::max(d_fMc, max_abs_diff(afma6::fMc(q), fMc));
    d_eJe = std::max(d_eJe, max_abs_diff<6, 6>(afma6::eJe(q), eJe));
  }
  EXPECT_LT(d_fMe, kTol);
  EXPECT_LT(d_fMc, kTol);
  EXPECT_LT(d_eJe, kTol);
}

// vpFeaturePoint works in normalized coordinates x = (u - u0) / px; ours in
// pixels: L_uv = diag(px, py) L_xy.
TEST(VispInteraction, PointInPixelsIsViSPsPointScaledByTheFocalLengths) {
  const auto cam = CameraIntrinsics<double>::paper();
  std::mt19937 gen(26);
  std::uniform_real_distribution<double> u(0.0, cam.width), v(0.0, cam.height), Z(0.2, 2.0);
  double d = 0.0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Vec2<double> uv(u(gen), v(gen));
    const double z = Z(gen);
    vpFeaturePoint p;
    p.buildFrom((uv(0) - cam.u0) / cam.fu, (uv(1) - cam.v0) / cam.fv, z);
    vpMatrix L = p.interaction();
    for (unsigned c = 0; c < 6; ++c) {
      L[0][c] *= cam.fu;
      L[1][c] *= cam.fv;
    }
    // Entries reach a few thousand pixels per unit twist: a relative bound.
    d = std::max(d, max_abs_diff<2, 6>(interaction_point_pixel(uv, z, cam), L) / (cam.fu * cam.fu));
  }
  EXPECT_LT(d, kTol);
}

// PBVS: s = (c*t_c, theta-u of c*R_c), ViSP's vpFeatureTranslation::cdMc and
// vpFeatureThetaU::cdRc stacked, at random relative poses up to 170 deg.
TEST(VispInteraction, PbvsIsViSPsTranslationAndThetaUStacked) {
  std::mt19937 gen(27);
  std::uniform_real_distribution<double> t(-0.5, 0.5), axis(-1.0, 1.0), angle(0.0, 2.97);
  double d = 0.0;
  for (int trial = 0; trial < kTrials; ++trial) {
    Vec3<double> a(axis(gen), axis(gen), axis(gen));
    a.normalize();
    const Pose<double> cdMc =
        pose_from_translation_thetau(Vec3<double>(t(gen), t(gen), t(gen)), Vec3<double>(angle(gen) * a));
    vpHomogeneousMatrix M;
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned c = 0; c < 3; ++c) M[r][c] = cdMc.R(static_cast<int>(r), static_cast<int>(c));
      M[r][3] = cdMc.t(static_cast<int>(r));
    }
    vpFeatureTranslation s_t(vpFeatureTranslation::cdMc);
    s_t.buildFrom(M);
    vpFeatureThetaU s_tu(vpFeatureThetaU::cdRc);
    s_tu.buildFrom(M);
    vpMatrix L;
    L.stack(s_t.interaction());
    L.stack(s_tu.interaction());
    d = std::max(d, max_abs_diff<6, 6>(interaction_pbvs(cdMc), L));
  }
  EXPECT_LT(d, kTol);
}
