// Checks at the firmware boundary on what the feature sensor delivers: the
// tracked points' values (finite, depths positive), points far outside the
// image, a frame that did not advance, a frame too old or from the future.
// Each failure has its own status. A frame with hidden points passes: the
// controller decides (the classical laws refuse it, MPPI predicts them).
#pragma once

#include <cstdint>

#include "mppi_vs/firmware/feature_frame.hpp"

namespace mppi_vs {

struct FrameGuardConfig {
  float width_px = 640.0f, height_px = 480.0f;
  /// A point farther than this outside the image is a tracker error
  /// (kPointOutOfImage); nearer, it is a real point leaving the view [px].
  float far_outside_px = 640.0f;
  /// Frames older than this at the start of the period are refused; 0: no
  /// check. MPPI moves a frame to now through the twists since its capture,
  /// so this is the bound of its latency compensation [ns], range 0..300 ms
  /// (the predictor's history at 50 Hz, frame_predictor.hpp).
  std::uint64_t max_age_ns = 200'000'000;
  /// Tolerated clock skew for a capture time after "now" [ns].
  std::uint64_t max_future_ns = 1'000'000;
};

/// Stateful: remembers the last accepted sequence number.
class FrameGuard {
 public:
  explicit FrameGuard(const FrameGuardConfig& config = {}) : config_(config) {}

  /// kOk if the frame can be used at time now_ns [ns, the frame's clock].
  template <class T>
  Status check(const FeatureFrame<T>& f, std::uint64_t now_ns) {
    const Status s = validate_tracked(f);
    if (s != Status::kOk) return s;
    const T far = static_cast<T>(config_.far_outside_px);
    for (int i = 0; i < kNumPoints; ++i) {
      if ((f.visible_mask & (1u << i)) == 0u) continue;
      const T u = f.uv[i](0), v = f.uv[i](1);
      if (u < -far || v < -far || u > static_cast<T>(config_.width_px) + far ||
          v > static_cast<T>(config_.height_px) + far)
        return Status::kPointOutOfImage;
    }
    if (have_last_ && f.sequence == last_sequence_) return Status::kStaleFrame;
    if (f.stamp_ns > now_ns + config_.max_future_ns) return Status::kBadTimestamp;
    if (config_.max_age_ns > 0 && now_ns > f.stamp_ns && now_ns - f.stamp_ns > config_.max_age_ns)
      return Status::kFrameTooOld;
    have_last_ = true;
    last_sequence_ = f.sequence;
    return Status::kOk;
  }

  void reset() { have_last_ = false; }
  const FrameGuardConfig& config() const { return config_; }

 private:
  FrameGuardConfig config_;
  bool have_last_ = false;
  std::uint32_t last_sequence_ = 0;
};

}  // namespace mppi_vs
