// The adaptive temperature (temperature.hpp) and the proposal groups
// (proposals.hpp): closed forms, the independent reference MPPI, the
// classical laws the ancillary sequences must start with, and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "closed_loop.hpp"
#include "mppi_reference.hpp"
#include "mppi_vs/firmware/classical.hpp"
#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/firmware/mppi/pbvs_model.hpp"
#include "mppi_vs/firmware/mppi/temperature.hpp"
#include "mppi_vs/model/interaction.hpp"
#include "mppi_vs/platform/host/thread_pool.hpp"
#include "reference_ibvs.hpp"
#include "test_support.hpp"

using namespace mppi_vs;
using namespace mppi_vs::mppi;

namespace {
constexpr int kK = 64, kT = 20;
using test::kGoal;
using test::kStart;
const auto kCam = CameraIntrinsics<double>::paper();

IbvsModel ibvs_model() { return make_ibvs_model(test::target_at(kGoal), CameraIntrinsics<float>::paper()); }

// ESS of w_k = exp(-k / lambda), k = 0..n-1, in closed form: with q = e^(-1/lambda),
// (sum q^k)^2 / sum q^2k = (1 - q^n)(1 + q) / ((1 - q)(1 + q^n)).
double ess_of_ramp(int n, double lambda) {
  const double q = std::exp(-1.0 / lambda), qn = std::pow(q, n);
  return (1.0 - qn) * (1.0 + q) / ((1.0 - q) * (1.0 + qn));
}
}  // namespace

TEST(AdaptiveTemperature, MeetsTheTargetOfAClosedFormRamp) {
  constexpr int n = 256;
  float state[n], zero[n] = {}, z[n];
  for (int k = 0; k < n; ++k) state[k] = static_cast<float>(k);
  for (float gamma : {0.05f, 0.1f, 0.3f, 0.7f}) {
    float ess = 0.0f;
    const TemperatureChoice c = fit_temperature(state, zero, n, gamma, 1e-3f, 1e7f, z, ess);
    ASSERT_EQ(c.fit, TemperatureFit::kOnTarget) << gamma;
    // The root of the closed form, by bisection in double to the last bit.
    double lo = 1e-3, hi = 1e7;
    const double target = static_cast<double>(gamma) * n;
    for (int i = 0; i < 200; ++i) (ess_of_ramp(n, std::sqrt(lo * hi)) >= target ? hi : lo) = std::sqrt(lo * hi);
    EXPECT_NEAR(static_cast<double>(c.lambda) / hi, 1.0, 1e-4) << gamma;
    EXPECT_NEAR(static_cast<double>(ess), target, 1e-3 * n) << gamma;
    EXPECT_EQ(z[0], 0.0f);  // the exponents are relative to the best sample
  }
}

TEST(AdaptiveTemperature, DegenerateCostsStopAtABoundWithTheirOwnFit) {
  float tied[8] = {3, 3, 3, 3, 3, 3, 3, 3}, zero[8] = {}, z[8], ess = 0.0f;
  EXPECT_EQ(fit_temperature(tied, zero, 8, 0.5f, 1e-3f, 1e7f, z, ess).fit, TemperatureFit::kAtMinimum);
  EXPECT_FLOAT_EQ(ess, 8.0f);
  const float inf = std::numeric_limits<float>::infinity();
  float split[4] = {0.0f, 1e12f, inf, inf};  // two valid samples, far apart
  float zero4[4] = {}, z4[4];
  const TemperatureChoice c = fit_temperature(split, zero4, 4, 0.9f, 1e-3f, 1e7f, z4, ess);
  EXPECT_EQ(c.fit, TemperatureFit::kAtMaximum);
  EXPECT_EQ(c.lambda, 1e7f);
  EXPECT_FLOAT_EQ(ess, 1.0f);
}

TEST(MixtureCorrection, IsZeroForCoincidentGroupsAndLogAlphaForDisjointOnes) {
  GroupLayout layout;
  ASSERT_TRUE(make_group_layout(100, 16, 0.25f, 0.1f, true, layout));  // 7 blocks: 4 plan, 2 ancillary, 1 brake
  EXPECT_EQ(layout.end[0], 4);
  EXPECT_EQ(layout.end[1], 6);
  EXPECT_FLOAT_EQ(layout.alpha[0], 0.64f);
  EXPECT_FLOAT_EQ(layout.alpha[1], 0.32f);
  EXPECT_FLOAT_EQ(layout.alpha[2], 0.04f);  // the partial last block
  const float lambda = 100.0f;
  const float same[3] = {0.0f, 0.0f, 0.0f}, far[3] = {1e9f, 1e9f, 1e9f};
  EXPECT_NEAR(mixture_correction(layout, 1, same, lambda), 0.0f, 1e-4f);
  EXPECT_NEAR(mixture_correction(layout, 1, far, lambda), lambda * std::log(0.32f), 1e-3f);
  EXPECT_FALSE(make_group_layout(64, 16, 0.5f, 0.5f, true, layout));    // no block left for the plan
  EXPECT_FALSE(make_group_layout(64, 16, 0.25f, 0.0f, false, layout));  // no ancillary law
}

namespace {
// The reference's ancillary sequence: C-IBVS CASE #0 rolled out in the
// reference dynamics, with Eigen's complete orthogonal decomposition for the
// pseudo-inverse (the core: the normal equations in float).
test::ReferenceMppi::Ancillary reference_cibvs(const test::ReferenceMppi::Dynamics& f, double dt) {
  const VisualTarget<double> target = make_target(kGoal, paper_object_points<double>(), kCam);
  return [f, dt, target](const Eigen::VectorXd& x0) {
    Eigen::MatrixXd u(kT, 6);
    Eigen::VectorXd x = x0;
    for (int t = 0; t < kT; ++t) {
      Eigen::MatrixXd L(8, 6);
      Eigen::VectorXd e(8);
      for (int i = 0; i < kNumPoints; ++i) {
        const Vec2<double> uv(x(2 * i), x(2 * i + 1));
        L.middleRows<2>(2 * i) = interaction_point_pixel(uv, x(8 + i), kCam);
        e.segment<2>(2 * i) = uv - target.uv[static_cast<std::size_t>(i)];
      }
      const Vec6<double> v =
          saturate_twist_scaled<double>(-0.5 * L.completeOrthogonalDecomposition().solve(e), 0.2, 0.7);
      u.row(t) = v.transpose();
      x = f(x, v, dt);
    }
    return u;
  };
}

double ibvs_gap_against_reference(const MppiParams& p) {
  auto fq =
      test::reference_ibvs(make_target(kGoal, paper_object_points<double>(), kCam), kCam, InteractionCase::kCurrent);
  test::ReferenceMppi ref(kK, kT, p, fq.first, fq.second);
  ref.ancillary = reference_cibvs(fq.first, static_cast<double>(p.dt));
  MppiCore<IbvsModel, kK, kT> core;
  EXPECT_EQ(core.configure(p, ibvs_model()), Status::kOk);
  const Eigen::VectorXd x0d = test::reference_ibvs_state(test::frame_at(kStart));
  float x0[IbvsModel::kStateDim] = {};
  for (int i = 0; i < 12; ++i) x0[i] = static_cast<float>(x0d(i));
  double gap = 0.0;
  for (int n = 0; n < 3; ++n) {
    Vec6<float> u;
    EXPECT_EQ(core.solve(x0, u), Status::kOk);
    const Eigen::VectorXd want = ref.solve(x0d);
    gap = std::max(gap, (u.cast<double>() - want).norm() / want.norm());
    if (p.ess_fraction > 0.0f) {
      EXPECT_NEAR(static_cast<double>(core.stats().lambda) / ref.last_lambda, 1.0, 1e-3) << n;
    }
  }
  return gap;
}
}  // namespace

TEST(MppiReference, ProposalGroupsAgreeWithReference) {
  MppiParams p = paper_params();
  p.ancillary_fraction = 0.25f;  // 1 of the 4 blocks
  p.brake_fraction = 0.25f;
  EXPECT_LT(ibvs_gap_against_reference(p), 2e-3);
  p.lambda = 1e5f;  // soft weights: every group contributes, and so does the correction
  p.keep_nominal_sample = true;
  p.antithetic = true;
  p.nu = 2.0f;  // a narrow proposal, so that the groups' densities differ
  EXPECT_LT(ibvs_gap_against_reference(p), 2e-4);
}

TEST(MppiReference, AdaptiveTemperatureAgreesWithReference) {
  MppiParams p = paper_params();
  p.ess_fraction = 0.2f;
  EXPECT_LT(ibvs_gap_against_reference(p), 2e-3);
  p.ancillary_fraction = 0.25f;
  p.keep_nominal_sample = true;
  p.nu = 2.0f;
  EXPECT_LT(ibvs_gap_against_reference(p), 2e-3);
}

TEST(AncillarySequence, StartsWithEachClassicalLawsCommand) {
  // The first twist of each model's ancillary sequence is its classical law's
  // command on the same frame (classical.hpp: Jacobi-SVD pseudo-inverse).
  const FeatureFrame<float> f = test::frame_at(kStart);
  const VisualTarget<float> target = test::target_at(kGoal);
  ClassicalParams<float> cp;
  cp.cam_hat = CameraIntrinsics<float>::paper();
  float u[kT][6];
  auto gap = [&](const Vec6<float>& want) {
    double g = 0.0;
    for (int j = 0; j < 6; ++j) g = std::max(g, std::abs(static_cast<double>(u[0][j] - want(j))));
    return g / static_cast<double>(want.norm());
  };
  Vec6<float> want;
  ClassicalIbvs<float> c_ibvs;
  ASSERT_EQ(c_ibvs.configure(cp, target), Status::kOk);
  ASSERT_EQ(c_ibvs.reset(f), Status::kOk);
  ASSERT_EQ(c_ibvs.step(f, want), Status::kOk);
  IbvsModel mi = ibvs_model();
  float xi[IbvsModel::kStateDim];
  std::array<float, kNumPoints> Z;
  for (int i = 0; i < kNumPoints; ++i) Z[static_cast<std::size_t>(i)] = f.cP[static_cast<std::size_t>(i)](2);
  mi.make_state(f, Z, xi);
  mi.ancillary_sequence<kT>(xi, 0.02f, u);
  EXPECT_LT(gap(want), 1e-4);

  Classical3dvs<float> c_3d;
  ASSERT_EQ(c_3d.configure(cp, target), Status::kOk);
  ASSERT_EQ(c_3d.reset(f), Status::kOk);
  ASSERT_EQ(c_3d.step(f, want), Status::kOk);
  Dvs3dModel m3;
  m3.set_target(target);
  float x3[Dvs3dModel::kStateDim];
  m3.make_state(f, Z, x3);
  m3.ancillary_sequence<kT>(x3, 0.02f, u);
  EXPECT_LT(gap(want), 1e-4);

  ClassicalPbvs<float> c_pbvs;
  ASSERT_EQ(c_pbvs.configure(cp, target), Status::kOk);
  ASSERT_EQ(c_pbvs.reset(f), Status::kOk);
  ASSERT_EQ(c_pbvs.step(f, want), Status::kOk);
  PbvsModel<PbvsVisibility::kEq17> mp;
  mp.set_target(target, CameraIntrinsics<float>::paper());
  float xp[PbvsModel<PbvsVisibility::kEq17>::kStateDim];
  mp.make_state(f, Z, xp);
  mp.ancillary_sequence<kT>(xp, 0.02f, u);
  EXPECT_LT(gap(want), 1e-4);
}

TEST(AncillarySequence, IsScaledIntoTighterControlBounds) {
  // g(v) bounds tighter than the Afma6's (|w_i| <= 0.05 rad/s): the core
  // gives the law those bounds, so the sequence's first twist is C-IBVS's
  // scaled into them, its direction kept. A clamp of the law's 0.2 / 0.7
  // twist per component would turn it.
  const FeatureFrame<float> f = test::frame_at(kStart);
  ClassicalParams<float> cp;
  cp.cam_hat = CameraIntrinsics<float>::paper();
  cp.w_max = 0.05f;
  ClassicalIbvs<float> c_ibvs;
  Vec6<float> want;
  ASSERT_EQ(c_ibvs.configure(cp, test::target_at(kGoal)), Status::kOk);
  ASSERT_EQ(c_ibvs.reset(f), Status::kOk);
  ASSERT_EQ(c_ibvs.step(f, want), Status::kOk);
  ASSERT_EQ(want.tail<3>().cwiseAbs().maxCoeff(), 0.05f);  // the bound binds
  MppiParams p;
  p.set_bounds(1.0f, 0.05f);
  static MppiCore<IbvsModel, kK, kT> core;
  ASSERT_EQ(core.configure(p, ibvs_model()), Status::kOk);
  float x0[IbvsModel::kStateDim];
  std::array<float, kNumPoints> Z;
  for (int i = 0; i < kNumPoints; ++i) Z[static_cast<std::size_t>(i)] = f.cP[static_cast<std::size_t>(i)](2);
  core.model().make_state(f, Z, x0);
  static float u[kT][6];
  ancillary_within_bounds<kT>(core.model(), x0, core.params(), u);
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(u[0][j], want(j), 1e-4f * want.norm()) << j;
}

TEST(AncillarySequence, PbvsErrorDecaysAtTheGainsExponentialRate) {
  // C-PBVS in its own model: c*t_c' = c*R_c v = -gain c*t_c, so after n steps
  // of dt the translation is (1 - gain dt)^n of the start (Euler), unsaturated.
  const Pose<double> near = pose_from_paper(0.02, -0.01, -0.8, 1.0, -2.0, 3.0);
  const FeatureFrame<float> f = test::frame_at(near);
  PbvsModel<PbvsVisibility::kNone> m;
  m.set_target(test::target_at(kGoal), CameraIntrinsics<float>::paper());
  constexpr int kSteps = 175;
  static float u[kSteps][6];
  constexpr int kD = PbvsModel<PbvsVisibility::kNone>::kStateDim;
  float x[kD][1], x0[kD];
  m.make_state(f, {}, x0);
  for (int i = 0; i < kD; ++i) x[i][0] = x0[i];
  m.ancillary_sequence<kSteps>(x0, 0.02f, u);
  for (int t = 0; t < kSteps; ++t) {
    float v[6][1];
    for (int j = 0; j < 6; ++j) v[j][0] = u[t][j];
    m.step<1>(x, v, 0.02f);
  }
  const double decay = std::pow(1.0 - 0.5 * 0.02, kSteps);  // 0.173
  for (int c = 0; c < 3; ++c) {
    const double start = static_cast<double>(x0[c]);
    EXPECT_NEAR(static_cast<double>(x[c][0]), start * decay, 1e-3 * std::abs(start) + 1e-6) << c;
  }
}

namespace {
// A closed loop with both mechanisms on (and a brake group).
template <class Executor>
std::vector<Vec6<float>> closed_loop(int steps, Executor& ex, std::uint64_t seed = 7) {
  MppiParams p = paper_params();
  p.seed = seed;
  p.ess_fraction = 0.1f;
  p.ancillary_fraction = 0.25f;
  p.brake_fraction = 0.25f;
  p.antithetic = p.keep_nominal_sample = true;
  return test::ibvs_closed_loop<kK, kT>(steps, ex, p, kStart, kGoal);
}
using test::bit_identical;
}  // namespace

TEST(MppiDeterminism, GroupsAndAdaptiveTemperatureGiveTheSameBitsForAnyThreadCount) {
  SerialExecutor serial;
  const auto ref = closed_loop(100, serial);
  EXPECT_FALSE(bit_identical(ref, closed_loop(100, serial, 8)));  // the seed matters
  for (int threads : {1, 2, 3, 4}) {
    platform::ThreadPool pool(threads);
    EXPECT_TRUE(bit_identical(ref, closed_loop(100, pool))) << threads << " threads";
  }
}

TEST(MppiCore, ProposalAndTemperatureParametersAreValidated) {
  auto status = [](auto edit) {
    MppiParams p = paper_params();
    edit(p);
    MppiCore<IbvsModel, kK, kT> core;
    return core.configure(p, ibvs_model());
  };
  EXPECT_EQ(status([](MppiParams& p) { p.ess_fraction = 1.5f; }), Status::kInvalidTemperature);
  EXPECT_EQ(status([](MppiParams& p) { p.ess_fraction = std::numeric_limits<float>::quiet_NaN(); }),
            Status::kInvalidTemperature);
  EXPECT_EQ(status([](MppiParams& p) {
              p.ess_fraction = 0.1f;
              p.lambda_min = 0.0f;
            }),
            Status::kInvalidTemperature);
  EXPECT_EQ(status([](MppiParams& p) {
              p.ess_fraction = 0.1f;
              p.lambda_max = 0.5f * p.lambda_min;
            }),
            Status::kInvalidTemperature);
  EXPECT_EQ(status([](MppiParams& p) { p.ancillary_fraction = -0.1f; }), Status::kInvalidParameter);
  EXPECT_EQ(status([](MppiParams& p) {
              p.brake_fraction = 0.8f;
              p.ancillary_fraction = 0.3f;
            }),
            Status::kInvalidParameter);
  EXPECT_EQ(status([](MppiParams& p) {
              p.ancillary_fraction = 0.25f;
              p.weighting = Weighting::kCostToGo;
            }),
            Status::kInvalidParameter);
  EXPECT_EQ(status([](MppiParams& p) { p.ancillary_fraction = 0.5f; }), Status::kOk);
}
