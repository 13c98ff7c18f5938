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
  f.occluded_point = 2;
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

TEST(FaultEpisodes, CommandsStayFiniteAndBoundedAndClassicalRecovers) {
  Faults drops, late, burst, occluded, too_late;
  drops.drop_rate = 0.3;
  late.latency_frames = 3;
  burst.burst_start_s = 1.0, burst.burst_duration_s = 2.0, burst.burst_px = 30.0;
  occluded.occluded_point = 1, occluded.occlusion_start_s = 2.0, occluded.occlusion_duration_s = 3.0;
  too_late.latency_frames = 8;  // 160 ms: every frame is older than the 100 ms bound
  const Faults* all[] = {&drops, &late, &burst, &occluded, &too_late};
  for (const Faults* f : all) {
    for (Scheme s : {Scheme::kClassicalIbvs, Scheme::kMppiIbvs}) {
      TaskSpec t = task113(s);
      t.faults = *f;
      const EpisodeResult r = test::run_task(t);
      EXPECT_TRUE(r.commands_finite);
      EXPECT_LE(r.max_abs_v, s == Scheme::kMppiIbvs ? 0.5 + 1e-7 : 0.2 + 1e-7);  // MPPI's g(v); C-IBVS saturation
      EXPECT_LE(r.max_abs_w, s == Scheme::kMppiIbvs ? 0.3 + 1e-7 : 0.7 + 1e-7);
      if (f != &burst) {
        EXPECT_GT(r.faulted_steps, 0);
      }
      if (s == Scheme::kClassicalIbvs && f != &too_late) {
        EXPECT_TRUE(r.success) << r.failure;
      }
      if (f == &too_late) {
        EXPECT_EQ(r.max_abs_v, 0.0);  // never a command from a stale frame
      }
    }
  }
}
