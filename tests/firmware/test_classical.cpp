// The classical laws: near the goal every law commands -lambda times the
// displacement (the first-order closed form), C-PBVS matches its closed form
// everywhere, the bounds hold, bad input gets its status and zero velocity.
#include <gtest/gtest.h>

#include <limits>

#include "mppi_vs/firmware/classical.hpp"
#include "test_support.hpp"

using namespace mppi_vs;

namespace {
const Pose<double> kGoal = paper_desired_pose_1<double>();

template <class Law>
Law make_law(InteractionCase c = InteractionCase::kCurrent, float lambda = 0.5f) {
  ClassicalParams<float> p;
  p.lambda = lambda;
  p.l_case = c;
  p.v_max = p.w_max = 1e3f;  // no saturation unless a test asks for it
  Law law;
  EXPECT_EQ(law.configure(p, test::target_at(kGoal)), Status::kOk);
  return law;
}

// Camera displaced from the goal by the small twist delta (camera frame):
// the features move by L delta, so pinv(L) e = delta and v = -lambda delta.
template <class Law>
void expect_first_order_law(Law law, double tol) {
  Vec6<double> delta;
  delta << 0.004, -0.003, 0.005, 0.002, -0.003, 0.004;
  const FeatureFrame<float> f = test::frame_at(kGoal * se3_exp(delta, 1.0));
  ASSERT_EQ(law.reset(f), Status::kOk);
  Vec6<float> v;
  ASSERT_EQ(law.step(f, v), Status::kOk);
  const Vec6<double> want = -0.5 * delta;
  EXPECT_LT((v.cast<double>() - want).norm(), tol * want.norm()) << v.transpose();
}
}  // namespace

TEST(ClassicalIbvs, FirstOrderLawInEveryCase) {
  for (int c = 0; c < 4; ++c)
    expect_first_order_law(make_law<ClassicalIbvs<float>>(static_cast<InteractionCase>(c)), 0.03);
}

TEST(Classical3dvs, FirstOrderLaw) { expect_first_order_law(make_law<Classical3dvs<float>>(), 0.03); }

TEST(ClassicalPbvs, FirstOrderLaw) { expect_first_order_law(make_law<ClassicalPbvs<float>>(), 0.03); }

TEST(ClassicalPbvs, ClosedFormAwayFromGoal) {
  const Pose<double> oMc = pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15);
  auto law = make_law<ClassicalPbvs<float>>();
  const auto f = test::frame_at(oMc);
  ASSERT_EQ(law.reset(f), Status::kOk);
  Vec6<float> v;
  ASSERT_EQ(law.step(f, v), Status::kOk);
  // c*Mc = c*Mo oMc: v = -lambda c*R_c^T c*t_c, w = -lambda theta-u(c*R_c).
  const Pose<double> cdMc = kGoal.inverse() * oMc;
  Vec6<double> want;
  want << -0.5 * (cdMc.R.transpose() * cdMc.t), -0.5 * thetau_from_rotation(cdMc.R);
  EXPECT_LT((v.cast<double>() - want).norm(), 1e-5);
}

TEST(Classical, ZeroAtTheGoal) {
  const auto f = test::frame_at(kGoal);
  Vec6<float> v;
  auto ibvs = make_law<ClassicalIbvs<float>>();
  ASSERT_EQ(ibvs.reset(f), Status::kOk);
  ASSERT_EQ(ibvs.step(f, v), Status::kOk);
  EXPECT_LT(v.norm(), 1e-5f);
}

TEST(Classical, SaturationScalesTheWholeTwist) {
  ClassicalParams<float> p;
  p.v_max = 0.2f;
  p.w_max = 0.7f;
  p.lambda = 50.0f;  // far beyond the bounds
  ClassicalPbvs<float> law;
  ASSERT_EQ(law.configure(p, test::target_at(kGoal)), Status::kOk);
  const auto f = test::frame_at(pose_from_paper(0.3, -0.2, -1.2, 10.0, -20.0, -50.0));
  ASSERT_EQ(law.reset(f), Status::kOk);
  Vec6<float> v;
  ASSERT_EQ(law.step(f, v), Status::kOk);
  for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(v(i)), 0.2f + 1e-6f);
  for (int i = 3; i < 6; ++i) EXPECT_LE(std::abs(v(i)), 0.7f + 1e-6f);
  EXPECT_NEAR(v.cwiseAbs().head<3>().maxCoeff() / 0.2f > v.cwiseAbs().tail<3>().maxCoeff() / 0.7f
                  ? v.cwiseAbs().head<3>().maxCoeff() / 0.2f
                  : v.cwiseAbs().tail<3>().maxCoeff() / 0.7f,
              1.0f, 1e-5f);  // one bound is met exactly: scaled, not clipped
}

TEST(Classical, BadInputGivesStatusAndZeroVelocity) {
  const auto good = test::frame_at(pose_from_paper(0.1, 0.0, -1.0, 0.0, 0.0, 20.0));
  auto law = make_law<ClassicalIbvs<float>>();
  Vec6<float> v = Vec6<float>::Constant(7.0f);
  EXPECT_EQ(law.step(good, v), Status::kNotInitialized);
  EXPECT_EQ(v.norm(), 0.0f);
  ASSERT_EQ(law.reset(good), Status::kOk);
  struct Case {
    const char* name;
    void (*spoil)(FeatureFrame<float>&);
    Status want;
  };
  const Case cases[] = {
      {"nan pixel", [](FeatureFrame<float>& f) { f.uv[1](0) = std::numeric_limits<float>::quiet_NaN(); },
       Status::kNonFiniteInput},
      {"inf point", [](FeatureFrame<float>& f) { f.cP[2](1) = std::numeric_limits<float>::infinity(); },
       Status::kNonFiniteInput},
      {"negative depth", [](FeatureFrame<float>& f) { f.cP[0](2) = -0.5f; }, Status::kInvalidDepth},
      {"lost point", [](FeatureFrame<float>& f) { f.visible_mask = 0x7u; }, Status::kFeatureLost},
  };
  for (const Case& c : cases) {
    FeatureFrame<float> bad = good;
    c.spoil(bad);
    v.setConstant(7.0f);
    EXPECT_EQ(law.step(bad, v), c.want) << c.name;
    EXPECT_EQ(v.norm(), 0.0f) << c.name;
  }
  EXPECT_EQ(law.step(good, v), Status::kOk);  // recovers
  EXPECT_GT(v.norm(), 0.0f);
}

TEST(Classical, InvalidParametersAreRejected) {
  ClassicalParams<float> p;
  p.lambda = 0.0f;
  ClassicalIbvs<float> law;
  EXPECT_EQ(law.configure(p, test::target_at(kGoal)), Status::kInvalidParameter);
  Vec6<float> v;
  EXPECT_EQ(law.step(test::frame_at(kGoal), v), Status::kInvalidParameter);
  p.lambda = 0.5f;
  p.cam_hat.fu = -1.0f;
  EXPECT_EQ(law.configure(p, test::target_at(kGoal)), Status::kInvalidParameter);
}

// An infinite gain or bound passed a bare "> 0" test, and the command came
// out NaN with kOk (inf x 0 in the saturation); a non-finite target made
// the error, and so the command, NaN. Each is refused at configure, and the
// law then commands zero.
TEST(Classical, NonFiniteParametersAndTargetsAreRejected) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  struct ParamCase {
    const char* name;
    void (*spoil)(ClassicalParams<float>&);
  };
  const ParamCase param_cases[] = {
      {"lambda inf", [](ClassicalParams<float>& p) { p.lambda = kInf; }},
      {"dt inf", [](ClassicalParams<float>& p) { p.dt = kInf; }},
      {"v_max inf", [](ClassicalParams<float>& p) { p.v_max = kInf; }},
      {"w_max inf", [](ClassicalParams<float>& p) { p.w_max = kInf; }},
      {"fu inf", [](ClassicalParams<float>& p) { p.cam_hat.fu = kInf; }},
      {"u0 NaN", [](ClassicalParams<float>& p) { p.cam_hat.u0 = kNaN; }},
      {"v0 inf", [](ClassicalParams<float>& p) { p.cam_hat.v0 = -kInf; }},
  };
  struct TargetCase {
    const char* name;
    void (*spoil)(VisualTarget<float>&);
  };
  const TargetCase target_cases[] = {
      {"s* NaN", [](VisualTarget<float>& t) { t.uv[2](0) = kNaN; }},
      {"P* inf", [](VisualTarget<float>& t) { t.cP[1](1) = kInf; }},
      {"Z* negative", [](VisualTarget<float>& t) { t.cP[0](2) = -0.5f; }},
      {"cdMo NaN", [](VisualTarget<float>& t) { t.cdMo.t(2) = kNaN; }},
  };
  const auto frame = test::frame_at(pose_from_paper(0.1, 0.0, -1.0, 0.0, 0.0, 20.0));
  const auto expect_refused = [&](auto law, const ClassicalParams<float>& p, const VisualTarget<float>& t,
                                  const char* name) {
    EXPECT_EQ(law.configure(p, t), Status::kInvalidParameter) << name;
    EXPECT_EQ(law.reset(frame), Status::kInvalidParameter) << name;
    Vec6<float> v = Vec6<float>::Constant(7.0f);
    EXPECT_EQ(law.step(frame, v), Status::kInvalidParameter) << name;
    EXPECT_EQ(v.norm(), 0.0f) << name;
  };
  for (const ParamCase& c : param_cases) {
    ClassicalParams<float> p;
    c.spoil(p);
    expect_refused(ClassicalIbvs<float>(), p, test::target_at(kGoal), c.name);
    expect_refused(Classical3dvs<float>(), p, test::target_at(kGoal), c.name);
    expect_refused(ClassicalPbvs<float>(), p, test::target_at(kGoal), c.name);
  }
  for (const TargetCase& c : target_cases) {
    VisualTarget<float> t = test::target_at(kGoal);
    c.spoil(t);
    expect_refused(ClassicalIbvs<float>(), ClassicalParams<float>(), t, c.name);
    expect_refused(Classical3dvs<float>(), ClassicalParams<float>(), t, c.name);
    expect_refused(ClassicalPbvs<float>(), ClassicalParams<float>(), t, c.name);
  }
}

// CASE #0 and #3 build L_hat from the propagated depth estimate. A twist
// that drives it below zero (or a non-finite one, which makes it NaN) gives
// kInvalidDepth and zero velocity, where it used to command with the
// translation columns flipped; the cases that do not use the estimate, and
// measured depths, go on; reset() from a good frame restores it.
TEST(ClassicalIbvs, AnUnusableDepthEstimateGivesInvalidDepth) {
  const auto f = test::frame_at(pose_from_paper(0.1, -0.1, -1.0, 5.0, -10.0, 30.0));
  Vec6<float> retreat = Vec6<float>::Zero(), nan = Vec6<float>::Zero();
  retreat(2) = 200.0f;  // v_z 200 m/s for 20 ms: Z drops by 4 m
  nan(3) = std::numeric_limits<float>::quiet_NaN();
  for (const Vec6<float>& twist : {retreat, nan})
    for (const InteractionCase c : {InteractionCase::kCurrent, InteractionCase::kCurrentDesiredDepth,
                                    InteractionCase::kDesired, InteractionCase::kMean})
      for (const bool measured : {false, true}) {
        ClassicalParams<float> p;
        p.l_case = c;
        p.measured_depth = measured;
        ClassicalIbvs<float> law;
        ASSERT_EQ(law.configure(p, test::target_at(kGoal)), Status::kOk);
        ASSERT_EQ(law.reset(f), Status::kOk);
        law.observe_applied_twist(twist);
        EXPECT_FALSE(law.depth().valid());
        const bool uses_estimate = !measured && (c == InteractionCase::kCurrent || c == InteractionCase::kMean);
        Vec6<float> v = Vec6<float>::Constant(7.0f);
        EXPECT_EQ(law.step(f, v), uses_estimate ? Status::kInvalidDepth : Status::kOk) << static_cast<int>(c);
        EXPECT_EQ(v.norm() == 0.0f, uses_estimate) << static_cast<int>(c);
        ASSERT_EQ(law.reset(f), Status::kOk);
        EXPECT_EQ(law.step(f, v), Status::kOk) << static_cast<int>(c);
        EXPECT_GT(v.norm(), 0.0f);
      }
}

TEST(DepthEstimator, PropagationMatchesTrueMotionToSecondOrder) {
  // Move the camera with a twist for dt; the estimate's error is O(dt^2).
  const Pose<double> oMc = pose_from_paper(0.1, -0.1, -1.0, 5.0, -10.0, 30.0);
  Vec6<double> xi;
  xi << 0.05, -0.03, 0.1, 0.1, -0.2, 0.3;
  const auto f0 = test::frame_at(oMc);
  for (double dt : {0.02, 0.01}) {
    DepthEstimator<double> est;
    std::array<Vec3<double>, kNumPoints> cP;
    std::array<Vec2<double>, kNumPoints> uv;
    for (std::size_t i = 0; i < kNumPoints; ++i) {
      cP[i] = f0.cP[i].cast<double>();
      uv[i] = f0.uv[i].cast<double>();
    }
    est.reset(cP);
    est.propagate(xi, uv, CameraIntrinsics<double>::paper(), dt);
    const auto f1 = test::frame_at(oMc * se3_exp(xi, dt));
    for (std::size_t i = 0; i < kNumPoints; ++i)
      EXPECT_NEAR(est.Z[i], f1.cP[i](2), 2.0 * dt * dt + 2e-6) << dt;  // float truth: 1e-6 m
  }
}

// With measured_depth, CASE #0 uses the frame's depths: after a reset at one
// pose and a step at another (no propagation in between), its command is
// that of a law reset at the second pose (whose estimate is those depths),
// and the propagating law's is not.
TEST(ClassicalIbvs, MeasuredDepthUsesTheFramesDepthsInsteadOfTheEstimate) {
  const auto f0 = test::frame_at(pose_from_paper(0.1, -0.1, -1.0, 5.0, -10.0, 30.0));
  const auto f1 = test::frame_at(pose_from_paper(0.05, -0.05, -0.9, 3.0, -5.0, 20.0));
  for (const InteractionCase c : {InteractionCase::kCurrent, InteractionCase::kMean}) {
    auto measured = make_law<ClassicalIbvs<float>>(c), estimated = make_law<ClassicalIbvs<float>>(c),
         fresh = make_law<ClassicalIbvs<float>>(c);
    ClassicalParams<float> p;
    p.l_case = c;
    p.v_max = p.w_max = 1e3f;
    p.measured_depth = true;
    ASSERT_EQ(measured.configure(p, test::target_at(kGoal)), Status::kOk);
    ASSERT_EQ(measured.reset(f0), Status::kOk);
    ASSERT_EQ(estimated.reset(f0), Status::kOk);
    ASSERT_EQ(fresh.reset(f1), Status::kOk);
    Vec6<float> v_measured, v_estimated, v_fresh;
    ASSERT_EQ(measured.step(f1, v_measured), Status::kOk);
    ASSERT_EQ(estimated.step(f1, v_estimated), Status::kOk);
    ASSERT_EQ(fresh.step(f1, v_fresh), Status::kOk);
    EXPECT_EQ(v_measured, v_fresh) << static_cast<int>(c);
    EXPECT_GT((v_estimated - v_fresh).norm(), 1e-3f * v_fresh.norm()) << static_cast<int>(c);
  }
}
