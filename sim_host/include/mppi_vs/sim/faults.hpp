// Faults of the feature path injected by the simulator: frame
// drops, measurement latency, bursts of pixel noise, a point occluded for a
// while. Applied between the camera and the controller's sensor port.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/firmware/rng.hpp"

namespace mppi_vs::sim {

struct Faults {
  double drop_rate = 0.0;                              ///< probability that a period's frame is not delivered [0, 1)
  int latency_frames = 0;                              ///< frames arrive this many periods after capture
  double burst_start_s = 0.0, burst_duration_s = 0.0;  ///< noise burst window [s]
  double burst_px = 0.0;                               ///< uniform +-burst_px on every pixel in the window
  unsigned occluded_mask = 0;                          ///< bit i: point i is hidden in the window (0: none)
  double occlusion_start_s = 0.0, occlusion_duration_s = 0.0;  ///< [s]

  bool any() const {
    return drop_rate > 0.0 || latency_frames > 0 || (burst_px > 0.0 && burst_duration_s > 0.0) ||
           (occluded_mask != 0u && occlusion_duration_s > 0.0);
  }
};

/// Turns the camera's frames into what the sensor delivers, one per period.
class FaultInjector {
 public:
  FaultInjector(const Faults& faults, std::uint64_t seed) : faults_(faults), rng_(seed ^ 0x6661756c74ULL) {}

  /// The frame captured at time t_s [s]; returns the frame to deliver this
  /// period, if any (a dropped period, or the latency queue filling up).
  std::optional<FeatureFrame<float>> pass(FeatureFrame<float> f, double t_s) {
    if (in(t_s, faults_.burst_start_s, faults_.burst_duration_s))
      for (auto& uv : f.uv)
        for (int j = 0; j < 2; ++j) uv(j) += static_cast<float>(faults_.burst_px * (2.0 * rng_.uniform_double() - 1.0));
    if (in(t_s, faults_.occlusion_start_s, faults_.occlusion_duration_s)) f.visible_mask &= ~faults_.occluded_mask;
    queue_.push_back(f);
    if (static_cast<int>(queue_.size()) <= faults_.latency_frames) return std::nullopt;
    const FeatureFrame<float> out = queue_.front();
    queue_.pop_front();
    if (faults_.drop_rate > 0.0 && rng_.uniform_double() < faults_.drop_rate) return std::nullopt;
    return out;
  }

 private:
  static bool in(double t, double start, double duration) { return t >= start && t < start + duration; }
  Faults faults_;
  Xorshift128Plus rng_;
  std::deque<FeatureFrame<float>> queue_;
};

}  // namespace mppi_vs::sim
