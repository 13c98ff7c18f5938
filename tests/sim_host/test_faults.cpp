// Faults of the feature path (sim/faults.hpp): the injector does what it says,
// and under each fault the controllers never command NaN or beyond their
// bounds, and C-IBVS still converges on task #113 once the fault is over.
#include <gtest/gtest.h>

#include "mppi_vs/sim/faults.hpp"
#include "sim_test_support.hpp"

using namespace mppi_vs;
using namespace mppi_vs::sim;

namespace {

FeatureFrame<float> frame(std::uint32_t k) {
  FeatureFrame<float> f;
  f.sequence = k;
  for (auto& uv : f.uv) uv = Vec2<float>(100.0f, 200.0f);
  return f;
}

TaskSpec task113(Scheme s) {
  TaskSpec t;
  t.scheme = s;
  t.oMc_init = pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15);
  t.oMc_desired = paper_desired_pose_1<double>();
  t.duration_s = 40.0;
  t.mppi.samples = 128;
  t.mppi.horizon = 64;
  t.mppi.v_max = 0.5;
  t.mppi.w_max = 0.3;
  return t;
}

}  // namespace

TEST(FaultInjector, LatencyDelaysByExactlyNFrames) {
  Faults f;
  f.latency_frames = 3;
  FaultInjector inj(f, 1);
  for (std::uint32_t k = 0; k < 20; ++k) {
    const auto out = inj.pass(frame(k), k * 0.02);
    ASSERT_EQ(out.has_value(), k >= 3) << k;
    if (out) {
      EXPECT_EQ(out->sequence, k - 3);
    }
  }
}

TEST(FaultInjector, DropsAtTheGivenRateAndOccludesOnlyInTheWindow) {
  Faults f;
  f.drop_rate = 0.25;
  f.occluded_mask = 0x4u;
  f.occlusion_start_s = 1.0;
  f.occlusion_duration_s = 0.5;
  FaultInjector inj(f, 7);
  int delivered = 0, masked = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double t = k * 0.02;
    const auto out = inj.pass(frame(static_cast<std::uint32_t>(k)), t);
    if (!out) continue;
    ++delivered;
    const bool in_window = t >= 1.0 && t < 1.5;
    EXPECT_EQ((out->visible_mask & 0x4u) == 0, in_window) << t;
    masked += in_window;
  }
  EXPECT_NEAR(static_cast<double>(delivered) / n, 0.75, 0.02);  // binomial sd 0.003
  EXPECT_GT(masked, 10);
}

TEST(FaultInjector, BurstAddsBoundedNoiseOnlyInTheWindow) {
  Faults f;
  f.burst_start_s = 0.2;
  f.burst_duration_s = 0.2;
  f.burst_px = 5.0;
  FaultInjector inj(f, 3);
  double largest = 0.0;
  for (int k = 0; k < 40; ++k) {
    const double t = k * 0.02;
    const auto out = inj.pass(frame(static_cast<std::uint32_t>(k)), t);
    ASSERT_TRUE(out);
    const double d = static_cast<double>(std::abs(out->uv[1](0) - 100.0f));
    if (t < 0.2 || t >= 0.4) {
      EXPECT_EQ(d, 0.0) << t;
    }
    EXPECT_LE(d, 5.0);
    largest = std::max(largest, d);
  }
  EXPECT_GT(largest, 1.0);
}

// Task #113 under each fault: no command non-finite or beyond its bound;
// C-IBVS (the stop policy) still converges once the fault is over; MPPI
// servos through it on its prediction: late frames moved to now, lost ones
// bridged without a zero command, hidden points predicted.
TEST(FaultEpisodes, CommandsStayBoundedClassicalRecoversAndMppiPredicts) {
  Faults drops, late, burst, occluded, two_hidden;
  drops.drop_rate = 0.3;
  late.latency_frames = 7;  // 140 ms
  burst.burst_start_s = 1.0, burst.burst_duration_s = 2.0, burst.burst_px = 30.0;
  occluded.occluded_mask = 0x2u, occluded.occlusion_start_s = 2.0, occluded.occlusion_duration_s = 3.0;
  two_hidden.occluded_mask = 0x5u, two_hidden.occlusion_start_s = 2.0, two_hidden.occlusion_duration_s = 1.0;
  const Faults* all[] = {&drops, &late, &burst, &occluded, &two_hidden};
  for (const Faults* f : all) {
    for (Scheme s : {Scheme::kClassicalIbvs, Scheme::kMppiIbvs}) {
      TaskSpec t = task113(s);
      t.faults = *f;
      const EpisodeResult r = test::run_task(t);
      const FeaturePathCounts& c = r.feature_path;
      EXPECT_TRUE(r.commands_finite);
      EXPECT_LE(r.max_abs_v, s == Scheme::kMppiIbvs ? 0.5 + 1e-7 : 0.2 + 1e-7);  // MPPI's g(v); C-IBVS saturation
      EXPECT_LE(r.max_abs_w, s == Scheme::kMppiIbvs ? 0.3 + 1e-7 : 0.7 + 1e-7);
      EXPECT_TRUE(r.success) << scheme_name(s) << " " << r.failure;
      if (s == Scheme::kClassicalIbvs) {
        if (f == &drops) {
          EXPECT_GT(c.faulted_by_status.at("no_frame"), 0);
        }
        if (f == &occluded || f == &two_hidden) {
          EXPECT_EQ(c.faulted_by_status.at("feature_lost"), 50 * 3 / (f == &occluded ? 1 : 3));
        }
        EXPECT_EQ(c.bridged_periods + c.predicted_points + c.late_frames, 0);
        continue;
      }
      if (f == &drops) {
        EXPECT_GT(c.bridged_periods, 100);
        EXPECT_EQ(c.zero_commands_bridged, 0);
      }
      if (f == &late) {
        EXPECT_GT(c.late_frames, 100);
      }
      if (f == &burst) {
        EXPECT_GT(c.gated_points, 0);
      }
      if (f == &occluded) {
        EXPECT_EQ(c.predicted_points, 150);
      }
      if (f == &two_hidden) {
        EXPECT_EQ(c.predicted_points, 50);
      }
      // Only before the start, while no frame has come: 7 periods of latency, or the first frames dropped.
      EXPECT_LE(r.faulted_steps, f == &late ? 7 : 2) << r.faulted_steps;
    }
  }
}

// Every frame older than the guard's bound (220 ms > 200 ms): the robot never
// moves, and the summary says why, for each period.
TEST(FaultEpisodes, EveryFrameTooOldStopsTheRobotWithThatCause) {
  Faults too_late;
  too_late.latency_frames = 11;
  for (Scheme s : {Scheme::kClassicalIbvs, Scheme::kMppiIbvs}) {
    TaskSpec t = task113(s);
    t.faults = too_late;
    t.duration_s = 2.0;
    const EpisodeResult r = test::run_task(t);
    EXPECT_EQ(r.max_abs_v, 0.0);
    EXPECT_EQ(r.max_abs_w, 0.0);
    EXPECT_EQ(r.faulted_steps, r.steps);
    EXPECT_EQ(r.feature_path.faulted_by_status.at("frame_too_old"), r.steps - 11);  // the first 11 had no frame
    EXPECT_EQ(r.feature_path.faulted_by_status.at("no_frame"), 11);
  }
}

// A robot whose joint controllers lag 100 ms: MPPI with the same lag in its
// rollouts servos task #113, and its commands stay bounded.
TEST(FaultEpisodes, MppiWithTheLagInItsModelServosALaggedRobot) {
  for (const double model_lag : {0.0, 0.1}) {
    TaskSpec t = task113(Scheme::kMppiIbvs);
    t.robot.lag_s = 0.1;
    t.mppi.model_lag_s = model_lag;
    const EpisodeResult r = test::run_task(t);
    EXPECT_TRUE(r.success) << model_lag << " " << r.failure;
    EXPECT_TRUE(r.commands_finite);
    EXPECT_LE(r.max_abs_v, 0.5 + 1e-7);
    EXPECT_LE(r.max_abs_w, 0.3 + 1e-7);
  }
}

// The gate (6 px) never refuses a point of a fault-free run, nor under
// Test 14's sensor noise (+-1 px, +-0.5 cm): with every frame complete and
// current, MPPI servos on the frames themselves.
TEST(FaultEpisodes, TheGateRefusesNothingWithoutFaults) {
  for (const bool noisy : {false, true}) {
    TaskSpec t = task113(Scheme::kMppiIbvs);
    if (noisy) t.noise = SensorNoise{1.0, 0.005};
    const EpisodeResult r = test::run_task(t);
    EXPECT_EQ(r.feature_path.gated_points, 0) << noisy;
    EXPECT_EQ(r.feature_path.bridged_periods + r.feature_path.predicted_points + r.feature_path.late_frames, 0);
    EXPECT_TRUE(r.success) << noisy;
  }
}
