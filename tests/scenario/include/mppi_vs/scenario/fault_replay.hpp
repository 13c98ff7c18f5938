// The recorded scenario replayed through the control loop that ships, as a
// real camera would deliver it: every frame 3 periods (60 ms) late, about one
// frame in seven lost (and a run of three), point 2 hidden for 20 periods and
// point 1 once 20 px off (a tracker's jump, for the gate). The hash of every
// command covers the frame predictor's paths (latency compensation, bridging,
// hidden points, the gate) on each target; it is a check of bits, not a
// physical trajectory (the recorded twists stay those of the fault-free run).
#pragma once

#include "mppi_vs/firmware/control_loop.hpp"
#include "mppi_vs/platform/ports.hpp"
#include "mppi_vs/scenario/replay.hpp"

namespace mppi_vs::scenario {

/// The fault pattern of period k (0-based) of the fault replay.
struct FaultPattern {
  static constexpr int kLatency = 3;  ///< periods between capture and delivery
  static constexpr std::uint64_t kPeriodNs = 20'000'000;
  static bool dropped(int k) { return k % 7 == 4 || (k >= 28 && k <= 30); }
  static bool point2_hidden(int k) { return k >= 15 && k < 35; }
  static bool point1_jumps(int k) { return k == 42; }
};

/// The loop's clock: the period's start, fixed for the period.
struct PeriodStartClock {
  std::uint64_t now = 0;
  std::uint64_t now_ns() const { return now; }
};

/// The periods of a fault replay that took each of the predictor's paths.
struct PredictionPaths {
  int late = 0, bridged = 0, hidden = 0, gated = 0;
};

/// Replays n periods of steps through ControlLoop with the fault pattern, a
/// constant joint reading q for a controller with a joint-limit term (or
/// none); the hash of the commands, and the first status that was neither ok
/// nor a frame the pattern withheld (kNoFrame); paths, if given, counts them.
template <class Controller>
ReplayResult replay_with_faults(Controller& controller, const Step* steps, int n, const Vec6<double>* q,
                                PredictionPaths* paths = nullptr) {
  PeriodStartClock clock;
  platform::MailboxFeatureSensor<float> sensor;
  platform::LatchVelocityActuator<float> actuator;
  platform::MailboxJointEncoder encoder;
  ControlLoop<float, Controller, PeriodStartClock, platform::MailboxFeatureSensor<float>,
              platform::LatchVelocityActuator<float>, platform::MailboxJointEncoder>
      loop(controller, clock, sensor, actuator, encoder);
  ReplayResult r;
  Fnv1a hash;
  for (int k = 0; k < n; ++k) {
    clock.now = static_cast<std::uint64_t>(k + 1) * FaultPattern::kPeriodNs;
    const int captured = k - FaultPattern::kLatency;
    if (captured >= 0 && !FaultPattern::dropped(k)) {
      FeatureFrame<float> f = frame_of(steps[captured], static_cast<std::uint32_t>(captured));
      f.stamp_ns = static_cast<std::uint64_t>(captured + 1) * FaultPattern::kPeriodNs;
      if (FaultPattern::point2_hidden(k)) f.visible_mask &= ~0x2u;
      if (FaultPattern::point1_jumps(k)) f.uv[0](0) += 20.0f;
      sensor.post(f);
    }
    if (k > 0) actuator.report_applied(Vec6<float>(Eigen::Map<const Vec6<float>>(steps[k - 1].applied)));
    encoder.post(q ? *q : Vec6<double>::Zero());
    const LoopTick<float> tick = loop.tick();
    if (tick.status != Status::kOk && tick.status != Status::kNoFrame && r.status == Status::kOk)
      r.status = tick.status;
    hash.add(tick.command.data(), sizeof(float) * 6);
    if (paths && tick.status == Status::kOk) {
      const PredictionReport& p = tick.prediction;
      paths->bridged += p.periods_bridged > 0;
      paths->late += p.periods_bridged == 0 && p.frame_age > 0;
      paths->hidden += p.periods_bridged == 0 && p.predicted_mask != 0u;
      paths->gated += p.gated_mask != 0u;
    }
    ++r.steps;
  }
  r.hash = hash.h;
  return r;
}

}  // namespace mppi_vs::scenario
