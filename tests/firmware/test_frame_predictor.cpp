// The frame predictor (firmware/frame_predictor.hpp) against the world
// computed in double: a camera moving under known twists, seen through the
// paper's camera. A late frame moved to now, a hidden point predicted over
// seconds, the gate, the bounds, and the nominal path's bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "mppi_vs/firmware/frame_predictor.hpp"
#include "mppi_vs/model/scene.hpp"
#include "test_support.hpp"

using namespace mppi_vs;

namespace {

constexpr double kDt = 0.02;
using Predictor = FramePredictor<16>;

// The world: the camera pose oMc [object frame] and what it sees.
struct World {
  Pose<double> oMc = test::kStart;
  std::uint64_t now_ns = 5'000'000'000;
  std::uint32_t sequence = 0;

  FeatureFrame<float> frame() {
    FeatureFrame<float> f = test::frame_at(oMc);
    f.sequence = ++sequence;
    f.stamp_ns = now_ns;
    return f;
  }
  std::array<float, kNumPoints> depths() const {
    std::array<float, kNumPoints> Z{};
    for (int i = 0; i < kNumPoints; ++i)
      Z[static_cast<std::size_t>(i)] =
          static_cast<float>(oMc.inverse().apply(paper_object_points<double>()[static_cast<std::size_t>(i)])(2));
    return Z;
  }
  // One period under the twist v [m/s, rad/s, camera frame], moved by M
  // (oMc_new = oMc M), and the predictor told of it.
  void move(Predictor& p, const Vec6<double>& v, const Pose<double>& M) {
    p.advance(v.cast<float>(), depths());
    oMc = oMc * M;
    now_ns += 20'000'000;
  }
  void move(Predictor& p, const Vec6<double>& v) { move(p, v, se3_exp(v, kDt)); }
};

Predictor configured(bool lift_with_estimate = true, FramePredictionParams params = {}) {
  Predictor p;
  EXPECT_EQ(p.configure(params, CameraIntrinsics<float>::paper(), static_cast<float>(kDt), lift_with_estimate),
            Status::kOk);
  return p;
}

double max_pixel_error(const FeatureFrame<float>& a, const FeatureFrame<float>& b) {
  double e = 0.0;
  for (int i = 0; i < kNumPoints; ++i) {
    const auto s = static_cast<std::size_t>(i);
    e = std::max(e, static_cast<double>((a.uv[s] - b.uv[s]).norm()));
  }
  return e;
}

// Every float of a and b has the same bits.
template <class M>
bool same_bits(const M& a, const M& b) {
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    std::uint32_t x = 0, y = 0;
    std::memcpy(&x, a.data() + i, sizeof x);
    std::memcpy(&y, b.data() + i, sizeof y);
    if (x != y) return false;
  }
  return true;
}

Vec6<double> twist(double vx, double vy, double vz, double wx, double wy, double wz) {
  return (Vec6<double>() << vx, vy, vz, wx, wy, wz).finished();
}

}  // namespace

// Closed forms, not se3_exp: a pure translation along the optical axis moves
// every point by -v_z t; a pure rotation about it turns the points by -w_z t.
// A frame captured 7 periods (140 ms) ago is moved to what the camera sees now.
TEST(FramePredictor, ALateFrameIsMovedToNowAsTheClosedFormsSay) {
  for (const bool along_z : {true, false}) {
    World w;
    Predictor p = configured();
    const FeatureFrame<float> first = w.frame();
    p.reset(first, w.depths());
    const FeatureFrame<float> captured = first;
    const Vec6<double> v = along_z ? twist(0, 0, 0.15, 0, 0, 0) : twist(0, 0, 0, 0, 0, 0.6);
    Pose<double> M;
    if (along_z)
      M.t = Vec3<double>(0.0, 0.0, 0.15 * kDt);
    else
      M.R << std::cos(0.6 * kDt), -std::sin(0.6 * kDt), 0.0, std::sin(0.6 * kDt), std::cos(0.6 * kDt), 0.0, 0.0, 0.0,
          1.0;
    for (int k = 0; k < 7; ++k) w.move(p, v, M);
    const int age = p.age_periods(captured.stamp_ns, w.now_ns);
    ASSERT_EQ(age, 7);
    ASSERT_EQ((p.begin_period(), p).correct(captured, age, w.depths()), Status::kOk);
    const FeatureFrame<float> truth = w.frame();
    EXPECT_LT(max_pixel_error(p.estimate(), truth), 2e-3) << (along_z ? "v_z" : "w_z");
    EXPECT_GT(max_pixel_error(captured, truth), 5.0);  // the motion is seen: 7 periods make pixels
    EXPECT_EQ(p.report().frame_age, 7);
    for (int i = 0; i < kNumPoints; ++i) {
      const auto s = static_cast<std::size_t>(i);
      EXPECT_LT((p.estimate().cP[s] - truth.cP[s]).norm(), 1e-5f);
    }
    EXPECT_LT((p.estimate().cMo.t - truth.cMo.t).norm(), 1e-5f);
    EXPECT_LT((p.estimate().cMo.R - truth.cMo.R).norm(), 1e-5f);
  }
}

// A hidden point through 3 s of a general twist, the three others measured
// each period: its prediction stays within 0.05 px of where it is, lifted
// with the true depth (IBVS's estimate) or with the frame's (3DVS, PBVS).
TEST(FramePredictor, AHiddenPointIsPredictedForSecondsThroughTheTwists) {
  for (const bool lift_with_estimate : {true, false}) {
    World w;
    Predictor p = configured(lift_with_estimate);
    p.reset(w.frame(), w.depths());
    const Vec6<double> v = twist(0.03, -0.02, 0.05, 0.1, -0.15, 0.3);
    for (int k = 0; k < 150; ++k) {
      w.move(p, v);
      FeatureFrame<float> f = w.frame();
      f.visible_mask = 0xDu;  // point 2 hidden
      ASSERT_EQ((p.begin_period(), p).correct(f, 0, w.depths()), Status::kOk) << k;
      EXPECT_EQ(p.report().predicted_mask, 0x2u);
    }
    const FeatureFrame<float> truth = w.frame();
    EXPECT_LT((p.estimate().uv[1] - truth.uv[1]).norm(), 0.05f);
    EXPECT_GT((truth.uv[1] - test::frame_at(test::kStart).uv[1]).norm(), 50.0f);  // it did move
    // Measured again, it is taken: within the gate.
    ASSERT_EQ((p.begin_period(), p).correct(w.frame(), 0, w.depths()), Status::kOk);
    EXPECT_EQ(p.report().predicted_mask, 0u);
  }
}

// With every frame current and complete the estimate is the frame, bit for bit.
TEST(FramePredictor, ACurrentCompleteFrameIsTheEstimateBitForBit) {
  World w;
  Predictor p = configured();
  p.reset(w.frame(), w.depths());
  for (int k = 0; k < 20; ++k) {
    w.move(p, twist(0.1, 0.0, -0.05, 0.0, 0.2, 0.1));
    const FeatureFrame<float> f = w.frame();
    ASSERT_EQ((p.begin_period(), p).correct(f, 0, w.depths()), Status::kOk);
    for (int i = 0; i < kNumPoints; ++i) {
      const auto s = static_cast<std::size_t>(i);
      EXPECT_TRUE(same_bits(p.estimate().uv[s], f.uv[s]));
      EXPECT_TRUE(same_bits(p.estimate().cP[s], f.cP[s]));
    }
    EXPECT_TRUE(same_bits(p.estimate().cMo.R, f.cMo.R));
    EXPECT_TRUE(same_bits(p.estimate().cMo.t, f.cMo.t));
    EXPECT_EQ(p.report().predicted_mask, 0u);
  }
}

// The gate: a point 20 px from its prediction is untracked this period and
// predicted; 3 px passes. Three points jumping leave too few measured: the
// frame is refused (kFeatureLost) and the period is bridged.
TEST(FramePredictor, APointFarFromItsPredictionIsGated) {
  World w;
  Predictor p = configured();
  p.reset(w.frame(), w.depths());
  w.move(p, twist(0.05, 0, 0, 0, 0, 0.2));
  FeatureFrame<float> f = w.frame();
  const FeatureFrame<float> truth = f;
  f.uv[0](0) += 20.0f;
  f.uv[3](1) -= 3.0f;
  ASSERT_EQ((p.begin_period(), p).correct(f, 0, w.depths()), Status::kOk);
  EXPECT_EQ(p.report().gated_mask, 0x1u);
  EXPECT_EQ(p.report().predicted_mask, 0x1u);
  EXPECT_LT((p.estimate().uv[0] - truth.uv[0]).norm(), 1e-2f);
  EXPECT_EQ(p.estimate().uv[3], f.uv[3]);

  w.move(p, twist(0.05, 0, 0, 0, 0, 0.2));
  f = w.frame();
  for (int i = 0; i < 3; ++i) f.uv[static_cast<std::size_t>(i)](0) += 30.0f;
  EXPECT_EQ((p.begin_period(), p).correct(f, 0, w.depths()), Status::kFeatureLost);
  EXPECT_EQ(p.report().gated_mask, 0x7u);
  EXPECT_EQ((p.begin_period(), p).bridge(Status::kFeatureLost), Status::kOk);
}

// The bounds: 10 periods (0.2 s) bridged, the 11th stops with the cause; a
// point hidden longer than 4 s stops the robot until it is measured; a frame
// older than the history is refused as too old.
TEST(FramePredictor, EachBoundEndsThePredictionWithItsCause) {
  World w;
  Predictor p = configured();
  p.reset(w.frame(), w.depths());
  for (int k = 1; k <= 10; ++k) {
    w.move(p, twist(0, 0, 0.05, 0, 0, 0));
    ASSERT_EQ((p.begin_period(), p).bridge(Status::kFrameTooOld), Status::kOk) << k;
    EXPECT_EQ(p.report().periods_bridged, k);
    EXPECT_EQ(p.report().frame, Status::kFrameTooOld);
  }
  w.move(p, twist(0, 0, 0.05, 0, 0, 0));
  EXPECT_EQ((p.begin_period(), p).bridge(Status::kFrameTooOld), Status::kFrameTooOld);
  ASSERT_EQ((p.begin_period(), p).correct(w.frame(), 0, w.depths()),
            Status::kOk);  // a frame after the stop is taken as it is

  for (int k = 1; k <= 200; ++k) {
    w.move(p, twist(0, 0, 0.01, 0, 0, 0));
    FeatureFrame<float> f = w.frame();
    f.visible_mask = 0x7u;
    ASSERT_EQ((p.begin_period(), p).correct(f, 0, w.depths()), Status::kOk) << k;
  }
  w.move(p, twist(0, 0, 0.01, 0, 0, 0));
  FeatureFrame<float> f = w.frame();
  f.visible_mask = 0x7u;
  EXPECT_EQ((p.begin_period(), p).correct(f, 0, w.depths()), Status::kFeatureLost);  // 201 periods: 4.02 s
  f = w.frame();
  f.uv[3](0) += 40.0f;  // far from its expired prediction: taken all the same
  EXPECT_EQ((p.begin_period(), p).correct(f, 0, w.depths()), Status::kOk);

  EXPECT_EQ(p.age_periods(w.now_ns - 15 * 20'000'000ull, w.now_ns), 15);
  EXPECT_EQ(p.age_periods(w.now_ns - 16 * 20'000'000ull, w.now_ns), -1);
  EXPECT_EQ(p.age_periods(w.now_ns - 3 * 20'000'000ull - 9'000'000ull, w.now_ns), 3);  // rounded to the period
  EXPECT_EQ((p.begin_period(), p).correct(w.frame(), 16, w.depths()), Status::kFrameTooOld);
}

TEST(FramePredictor, ParametersOutOfRangeAreRefused) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto cam = CameraIntrinsics<float>::paper();
  const FramePredictionParams good;
  EXPECT_EQ(validate(good), Status::kOk);
  std::vector<FramePredictionParams> bad(8, good);
  bad[0].max_bridge_s = -0.1f;
  bad[1].max_bridge_s = 2.0f;
  bad[2].max_hidden_s = nan;
  bad[3].max_hidden_points = 3;
  bad[4].max_hidden_points = -1;
  bad[5].gate_px = -1.0f;
  bad[6].gate_growth_px_per_s = nan;
  bad[7].gate_px = std::numeric_limits<float>::infinity();
  for (const FramePredictionParams& b : bad) {
    Predictor p;
    EXPECT_EQ(p.configure(b, cam, 0.02f, true), Status::kInvalidParameter);
    EXPECT_FALSE(p.configured());
  }
  Predictor p;
  EXPECT_EQ(p.configure(good, cam, 0.0f, true), Status::kInvalidParameter);
  EXPECT_EQ(p.configure(good, cam, nan, true), Status::kInvalidParameter);
}

// A point the gate refuses in 5 frames in a row is taken: a measurement that
// stays off the prediction says the prediction is what is off.
TEST(FramePredictor, APointGatedFiveFramesInARowIsTaken) {
  World w;
  Predictor p = configured();
  p.reset(w.frame(), w.depths());
  for (int k = 1; k <= 6; ++k) {
    w.move(p, twist(0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
    FeatureFrame<float> f = w.frame();
    f.uv[2](1) += 15.0f;  // the tracker sees point 3 15 px off every frame
    p.begin_period();
    ASSERT_EQ(p.correct(f, 0, w.depths()), Status::kOk) << k;
    EXPECT_EQ(p.report().gated_mask, k <= 5 ? 0x4u : 0x0u) << k;
    if (k == 6) {
      EXPECT_EQ(p.estimate().uv[2], f.uv[2]);
    }
  }
}
