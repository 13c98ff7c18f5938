// The MPPI core and its schemes against the independent reference MPPI of
// mppi_reference.hpp, and the core's guarantees: determinism over seeds and
// thread counts, bounds, bad input and parameters.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <utility>

#include "closed_loop.hpp"
#include "mppi_reference.hpp"
#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/firmware/mppi/pbvs_model.hpp"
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

IbvsModel ibvs_model(InteractionCase c) {
  return make_ibvs_model(test::target_at(kGoal), CameraIntrinsics<float>::paper(), c);
}

std::pair<test::ReferenceMppi::Dynamics, test::ReferenceMppi::Cost> reference_ibvs(InteractionCase l_case) {
  const auto cam = CameraIntrinsics<double>::paper();
  return test::reference_ibvs(make_target(kGoal, paper_object_points<double>(), cam), cam, l_case);
}

}  // namespace

// 3DVS and PBVS: the reference rolls out eq. 3 and eq. 16 with model/'s
// interaction matrices in double; the core uses its float lane kernels.
template <class Model, int K = kK>
double max_gap_against_reference(const Model& model, MppiParams p, test::ReferenceMppi::Dynamics f,
                                 test::ReferenceMppi::Cost q, const Eigen::VectorXd& x0d) {
  MppiCore<Model, K, kT> core;
  EXPECT_EQ(core.configure(p, model), Status::kOk);
  test::ReferenceMppi ref(K, kT, p, std::move(f), std::move(q));
  float x0[Model::kStateDim] = {};  // the joint rows (term off) stay zero
  for (int i = 0; i < static_cast<int>(x0d.size()); ++i) x0[i] = static_cast<float>(x0d(i));
  double gap = 0.0;
  for (int n = 0; n < 3; ++n) {
    Vec6<float> u;
    EXPECT_EQ(core.solve(x0, u), Status::kOk);
    const Eigen::VectorXd want = ref.solve(x0d);
    gap = std::max(gap, (u.cast<double>() - want).norm() / want.norm());
  }
  return gap;
}

Eigen::VectorXd points_step(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double dt, int offset) {
  Eigen::VectorXd next = x;
  for (int i = 0; i < kNumPoints; ++i) {
    const Vec3<double> P = x.segment<3>(offset + 3 * i);
    next.segment<3>(offset + 3 * i) += interaction_point_3d(P) * v * dt;
  }
  return next;
}

Eigen::VectorXd pbvs_step(const Eigen::VectorXd& x, const Eigen::VectorXd& v, double dt) {
  Eigen::VectorXd next = x;
  const Pose<double> cdMc = pose_from_translation_thetau<double>(x.head<3>(), x.segment<3>(3));
  Vec6<double> s_dot = interaction_pbvs(cdMc) * Vec6<double>(v);
  next.head<6>() += s_dot * dt;
  return next;
}

TEST(MppiReference, Dvs3dAndPbvsAgreeWithReference) {
  const VisualTarget<double> target =
      make_target(kGoal, paper_object_points<double>(), CameraIntrinsics<double>::paper());
  const auto frame = test::frame_at(kStart);
  Eigen::VectorXd P0(12), Ps(12);
  for (int i = 0; i < kNumPoints; ++i) {
    P0.segment<3>(3 * i) = frame.cP[static_cast<std::size_t>(i)].cast<double>();
    Ps.segment<3>(3 * i) = target.cP[static_cast<std::size_t>(i)];
  }
  const Pose<double> cdMc = kGoal.inverse() * kStart;
  Eigen::VectorXd s0(6);
  s0 << cdMc.t, thetau_from_rotation(cdMc.R);
  MppiParams p = paper_params();
  p.lambda = 1e-2f;
  Dvs3dModel m3;
  m3.set_target(test::target_at(kGoal));
  auto q3 = [Ps](const Eigen::VectorXd& x) { return 35.0 * (x - Ps).squaredNorm(); };
  auto f3 = [](const Eigen::VectorXd& x, const Eigen::VectorXd& v, double dt) { return points_step(x, v, dt, 0); };
  EXPECT_LT(max_gap_against_reference(m3, p, f3, q3, P0), 2e-3);

  p.lambda = 1e-3f;
  auto q_pbvs = [](const Eigen::VectorXd& x) { return 35.0 * x.head<6>().squaredNorm(); };
  PbvsModel<PbvsVisibility::kNone> m_none;
  m_none.set_target(test::target_at(kGoal), CameraIntrinsics<float>::paper());
  EXPECT_LT(max_gap_against_reference(m_none, p, pbvs_step, q_pbvs, s0), 2e-3);

  // eq. 17: the barrier on the normalized coordinates of the predicted points.
  auto q17 = [target](const Eigen::VectorXd& x) {
    const Pose<double> M = pose_from_translation_thetau<double>(x.head<3>(), x.segment<3>(3));
    double barrier = 0.0;
    for (int i = 0; i < kNumPoints; ++i) {
      const Vec3<double> cP = M.inverse().apply(target.cP[static_cast<std::size_t>(i)]);
      barrier += std::exp(-1e3 * (320.0 / 840.0 - std::abs(cP(0) / cP(2)))) +
                 std::exp(-1e3 * (240.0 / 840.0 - std::abs(cP(1) / cP(2))));
    }
    return 35.0 * x.head<6>().squaredNorm() + 150.0 * barrier;
  };
  PbvsModel<PbvsVisibility::kEq17> m17;
  m17.set_target(test::target_at(kGoal), CameraIntrinsics<float>::paper());
  EXPECT_LT(max_gap_against_reference(m17, p, pbvs_step, q17, s0), 2e-3);

  // eq. 18: the state augmented with the points.
  Eigen::VectorXd x18(18);
  x18 << s0, P0;
  auto f18 = [](const Eigen::VectorXd& x, const Eigen::VectorXd& v, double dt) {
    Eigen::VectorXd next = points_step(x, v, dt, 6);
    next.head<6>() = pbvs_step(x.head<6>(), v, dt);
    return next;
  };
  auto q18 = [Ps](const Eigen::VectorXd& x) {
    return 35.0 * x.head<6>().squaredNorm() + 150.0 * (x.tail<12>() - Ps).squaredNorm();
  };
  PbvsModel<PbvsVisibility::kEq18> m18;
  m18.set_target(test::target_at(kGoal), CameraIntrinsics<float>::paper());
  EXPECT_LT(max_gap_against_reference(m18, p, f18, q18, x18), 2e-3);
}

template <int K = kK>
double max_relative_gap(const MppiParams& p, InteractionCase c) {
  auto fq = reference_ibvs(c);
  return max_gap_against_reference<IbvsModel, K>(ibvs_model(c), p, std::move(fq.first), std::move(fq.second),
                                                 test::reference_ibvs_state(test::frame_at(kStart)));
}

TEST(MppiReference, IbvsAgreesWithReferenceAtPaperTemperature) {
  for (int c = 0; c < 4; ++c) EXPECT_LT(max_relative_gap(paper_params(), static_cast<InteractionCase>(c)), 2e-3) << c;
}

TEST(MppiReference, IbvsAgreesWithReferenceWithSoftWeights) {
  MppiParams p = paper_params();
  p.lambda = 1e6f;  // many samples share the weight: checks the averaging itself
  EXPECT_LT(max_relative_gap(p, InteractionCase::kCurrent), 2e-4);
  p.weighting = Weighting::kCostToGo;
  EXPECT_LT(max_relative_gap(p, InteractionCase::kCurrent), 2e-4);
  p.keep_nominal_sample = true;
  p.set_bounds(0.5f, 0.3f);
  EXPECT_LT(max_relative_gap(p, InteractionCase::kCurrent), 2e-4);
  p.cost_sigma2 << 0.5f, 0.4f, 0.3f, 0.2f, 0.1f, 0.05f;  // R from its own Sigma
  EXPECT_LT(max_relative_gap(p, InteractionCase::kCurrent), 2e-4);
  p.smoothing = Smoothing::kNone;  // the default smooths; the raw update too
  EXPECT_LT(max_relative_gap(p, InteractionCase::kCurrent), 2e-4);
}

TEST(MppiReference, AntitheticPairsAgreeWithReference) {
  MppiParams p = paper_params();
  p.antithetic = !paper_params().antithetic;  // whichever the default is not
  EXPECT_LT(max_relative_gap(p, InteractionCase::kCurrent), 2e-3);
  // Softer weights, though not so soft that the pairs cancel to nothing
  // (the gap is relative to the update); bounds and the nominal pair.
  p.lambda = 1e4f;
  p.keep_nominal_sample = true;
  p.set_bounds(0.5f, 0.3f);
  EXPECT_LT(max_relative_gap(p, InteractionCase::kCurrent), 2e-4);
  // A partial last block (56 = 3 x 16 + 8): a pair's two samples sit in the
  // two halves of a block's lanes (block_sample_of_lane), so the samples past
  // K are lanes 4-7 and 12-15; each step's cost-to-go weights too.
  p.antithetic = true;
  EXPECT_LT(max_relative_gap<56>(p, InteractionCase::kCurrent), 2e-4);
  p.weighting = Weighting::kCostToGo;
  EXPECT_LT(max_relative_gap<56>(p, InteractionCase::kCurrent), 2e-4);
}

TEST(MppiReference, SmoothingIsTheQuadraticLeastSquaresFit) {
  // The reference fits each 9-point window by least squares; the core uses
  // the Savitzky-Golay coefficients. Three steps, so the applied history
  // enters the fit; soft weights so the sequence is not flat.
  MppiParams p = paper_params();
  p.lambda = 1e6f;
  ASSERT_EQ(p.smoothing, Smoothing::kSavitzkyGolay9);
  EXPECT_LT(max_relative_gap(p, InteractionCase::kCurrent), 2e-4);
}

namespace {
// A closed loop inside the test: the controller's own model plays the world,
// so a run of many steps exercises the warm start and the step counter.
template <class Executor>
std::vector<Vec6<float>> closed_loop(int steps, Executor& ex, std::uint64_t seed = 7) {
  MppiParams p = paper_params();
  p.seed = seed;
  return test::ibvs_closed_loop<kK, kT>(steps, ex, p, kStart, kGoal);
}
using test::bit_identical;
}  // namespace

TEST(MppiDeterminism, SameSeedSameBitsOverAnEpisode) {
  SerialExecutor serial;
  const auto a = closed_loop(300, serial), b = closed_loop(300, serial);
  EXPECT_TRUE(bit_identical(a, b));
  const auto c = closed_loop(300, serial, 8);  // and the seed matters
  EXPECT_FALSE(bit_identical(a, c));
}

TEST(MppiDeterminism, OneTwoAndFourThreadsGiveTheSameBits) {
  SerialExecutor serial;
  const auto ref = closed_loop(100, serial);
  for (int threads : {1, 2, 3, 4}) {
    platform::ThreadPool pool(threads);
    EXPECT_TRUE(bit_identical(ref, closed_loop(100, pool))) << threads << " threads";
  }
}

TEST(MppiCore, ControlBoundsHoldOnEveryComponent) {
  MppiParams p = paper_params();
  p.set_bounds(0.5f, 0.3f);
  p.sigma2 = Vec6<float>::Constant(4.0f);  // wild exploration, pushing every bound
  MppiCore<IbvsModel, kK, kT> core;
  ASSERT_EQ(core.configure(p, ibvs_model(InteractionCase::kCurrent)), Status::kOk);
  float x0[IbvsModel::kStateDim] = {};
  const Eigen::VectorXd x = test::reference_ibvs_state(test::frame_at(kStart));
  for (int i = 0; i < 12; ++i) x0[i] = static_cast<float>(x(i));
  bool reached = false;
  for (int n = 0; n < 50; ++n) {
    Vec6<float> u;
    ASSERT_EQ(core.solve(x0, u), Status::kOk);
    for (int j = 0; j < 6; ++j) {
      EXPECT_LE(std::abs(u(j)), j < 3 ? 0.5f : 0.3f);
      reached = reached || std::abs(u(j)) == (j < 3 ? 0.5f : 0.3f);
      for (int t = 0; t < kT; ++t) EXPECT_LE(std::abs(core.control(t, j)), j < 3 ? 0.5f : 0.3f);
    }
  }
  EXPECT_TRUE(reached);  // the bounds were active, not just far away
}

TEST(MppiCore, InvalidParametersAreRejectedEachWithItsStatus) {
  auto status = [](void (*spoil)(MppiParams&)) {
    MppiParams p = paper_params();
    spoil(p);
    MppiCore<IbvsModel, kK, kT> core;
    return core.configure(p, ibvs_model(InteractionCase::kCurrent));
  };
  EXPECT_EQ(status([](MppiParams& p) { p.lambda = 0.0f; }), Status::kInvalidTemperature);
  EXPECT_EQ(status([](MppiParams& p) { p.lambda = std::numeric_limits<float>::quiet_NaN(); }),
            Status::kInvalidTemperature);
  EXPECT_EQ(status([](MppiParams& p) { p.sigma2(2) = -0.01f; }), Status::kInvalidVariance);
  EXPECT_EQ(status([](MppiParams& p) { p.cost_sigma2(1) = -1.0f; }), Status::kInvalidVariance);
  EXPECT_EQ(status([](MppiParams& p) { p.nu = 0.5f; }), Status::kInvalidParameter);
  EXPECT_EQ(status([](MppiParams& p) { p.dt = 0.0f; }), Status::kInvalidParameter);
  EXPECT_EQ(status([](MppiParams& p) {
              p.u_min(0) = 0.1f;  // v_min > 0: zero velocity outside the bounds
              p.u_max(0) = 0.2f;
            }),
            Status::kInvalidBounds);
  EXPECT_EQ(status([](MppiParams& p) { p.u_max(4) = -1.0f; }), Status::kInvalidBounds);
}

TEST(MppiCore, BadStateOrUnconfiguredGivesZero) {
  MppiCore<IbvsModel, kK, kT> core;
  float x0[IbvsModel::kStateDim] = {};
  Vec6<float> u = Vec6<float>::Constant(1.0f);
  EXPECT_EQ(core.solve(x0, u), Status::kInvalidParameter);
  EXPECT_EQ(u.norm(), 0.0f);
  ASSERT_EQ(core.configure(paper_params(), ibvs_model(InteractionCase::kCurrent)), Status::kOk);
  const Eigen::VectorXd x = test::reference_ibvs_state(test::frame_at(kStart));
  for (int i = 0; i < 12; ++i) x0[i] = static_cast<float>(x(i));
  x0[3] = std::numeric_limits<float>::quiet_NaN();
  u.setConstant(1.0f);
  EXPECT_EQ(core.solve(x0, u), Status::kNonFiniteInput);
  EXPECT_EQ(u.norm(), 0.0f);
  // Depth zero: every rollout divides by zero; no NaN may come out.
  for (int i = 0; i < 12; ++i) x0[i] = static_cast<float>(x(i));
  for (int i = 8; i < 12; ++i) x0[i] = 0.0f;
  u.setConstant(1.0f);
  const Status s = core.solve(x0, u);
  EXPECT_TRUE(s == Status::kOk || s == Status::kNoValidSample);
  EXPECT_TRUE(all_finite(u));
}

TEST(MppiCore, TooManyWorkersIsAStatus) {
  MppiCore<IbvsModel, kK, kT, 2> core;
  ASSERT_EQ(core.configure(paper_params(), ibvs_model(InteractionCase::kCurrent)), Status::kOk);
  platform::ThreadPool pool(3);
  float x0[IbvsModel::kStateDim] = {};
  const Eigen::VectorXd x = test::reference_ibvs_state(test::frame_at(kStart));
  for (int i = 0; i < 12; ++i) x0[i] = static_cast<float>(x(i));
  Vec6<float> u;
  EXPECT_EQ(core.solve(x0, u, pool), Status::kTooManyWorkers);
  EXPECT_EQ(u.norm(), 0.0f);
}

TEST(GaussianLanes, MatchesDoubleBoxMullerAndIsStandardNormal) {
  // The same uniforms through libm's log/sin/cos in double: a second method.
  GaussianLanes<8> g;
  g.seed(3, 5, 0);
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  GaussianLanes<8> g2 = g;  // lanes seeded from the streams of samples 0..7 at step 5
  for (int i = 0; i < 20000; ++i) {
    const GaussianLanes<8> before = g2;
    float z0[8], z1[8];
    g2.next_pair(z0, z1);
    for (int l = 0; l < 8; ++l) {
      // Recompute lane l's draw from its state before the step.
      std::uint64_t x = before.s0[l];
      const std::uint64_t y = before.s1[l];
      x ^= x << 23;
      const std::uint64_t r = (x ^ y ^ (x >> 17) ^ (y >> 26)) + y;
      const double u1 = static_cast<double>(static_cast<std::uint32_t>(r >> 40) + 1u) * 0x1.0p-24;
      const double a = 2.0 * M_PI * static_cast<double>((r >> 16) & 0xFFFFFFu) * 0x1.0p-24;
      const double rad = std::sqrt(-2.0 * std::log(u1));
      ASSERT_NEAR(z0[l], rad * std::cos(a), 2e-6 * (1.0 + rad));
      ASSERT_NEAR(z1[l], rad * std::sin(a), 2e-6 * (1.0 + rad));
      sum += static_cast<double>(z0[l]) + static_cast<double>(z1[l]);
      sum_sq += static_cast<double>(z0[l] * z0[l]) + static_cast<double>(z1[l] * z1[l]);
      n += 2;
    }
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);     // 320000 draws: std of the mean 0.0018
  EXPECT_NEAR(sum_sq / n, 1.0, 0.01);  // std of the variance estimate 0.0025
}

// The fixed-point sums hold at the int64 limits instead of overflowing: 4096 blocks of
// the largest value (a group term that validation does not bound) used to
// wrap the int64 accumulator negative (undefined behaviour), and two
// saturated workers' sums overflowed in the merge. In range the sums stay
// exact: 3 x 0.25 + 2 x (-0.5) is -0.25 exactly.
TEST(WeightedSums, SaturateInsteadOfOverflowing) {
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
  WeightedSums<2, 1> sums;
  const float big[6] = {1e30f, -1e30f, 4e6f, -4e6f, 0.0f, 0.0f};
  for (int b = 0; b < 4096; ++b) sums.add(b % 2, 0, 1.0f, big);
  for (int w = 0; w < 2; ++w) {
    EXPECT_EQ(sums.num[w][0][0], kMax);
    EXPECT_EQ(sums.num[w][0][1], kMin);
    EXPECT_EQ(sums.num[w][0][2], kMax);
    EXPECT_EQ(sums.num[w][0][3], kMin);
  }
  float d[6];
  sums.delta(0, d);
  EXPECT_GT(d[0], 0.0f);  // the merge saturates too: positive, not wrapped
  EXPECT_LT(d[1], 0.0f);
  EXPECT_EQ(d[4], 0.0f);
  WeightedSums<1, 1> exact;
  for (const float x : {0.25f, -0.5f, 0.25f, -0.5f, 0.25f}) {
    const float v[6] = {x, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
    exact.add(0, 0, 1.0f, v);
  }
  exact.delta(0, d);
  EXPECT_FLOAT_EQ(d[0], -0.05f);
}

TEST(WeightExp, MatchesLibmOnNonPositiveArgumentsAndFlushesBelow87) {
  double worst = 0.0;
  for (int i = 0; i <= 100000; ++i) {
    const float x = -87.0f * static_cast<float>(i) / 100000.0f;
    const double want = std::exp(static_cast<double>(x));
    const float got = weight_exp(x);
    const double ulp = static_cast<double>(std::nextafter(static_cast<float>(want), 1e30f) - static_cast<float>(want));
    worst = std::max(worst, std::abs(static_cast<double>(got) - want) / ulp);
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(weight_exp(0.0f), 1.0f);
  EXPECT_EQ(weight_exp(-88.0f), 0.0f);
  EXPECT_EQ(weight_exp(-std::numeric_limits<float>::infinity()), 0.0f);
  EXPECT_EQ(weight_exp(std::numeric_limits<float>::quiet_NaN()), 0.0f);
}

// The statistics against a closed form in double: costs {3, 1, inf, 2} at
// lambda 1 give S_min 1, three valid samples, weights 1, e^-1, e^-2 (and 0).
TEST(WholeTrajectoryStats, MinimumValidCountAndEffectiveSampleSize) {
  const float inf = std::numeric_limits<float>::infinity();
  const float cost[4] = {3.0f, 1.0f, inf, 2.0f};
  const SolveStats st = whole_trajectory_stats(cost, 1.0f);
  EXPECT_EQ(st.min_cost, 1.0f);
  EXPECT_EQ(st.valid_samples, 3);
  const double w1 = std::exp(-1.0), w2 = std::exp(-2.0);
  const double ess = (1 + w1 + w2) * (1 + w1 + w2) / (1 + w1 * w1 + w2 * w2);
  EXPECT_NEAR(static_cast<double>(st.effective_samples), ess, 1e-5);
  const float none[3] = {inf, inf, inf};
  const SolveStats empty = whole_trajectory_stats(none, 1.0f);
  EXPECT_EQ(empty.valid_samples, 0);
  EXPECT_EQ(empty.effective_samples, 0.0f);
}
