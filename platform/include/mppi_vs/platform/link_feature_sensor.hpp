// The FeatureSensor port over the feature link (feature_link.hpp): each
// read() takes the bytes waiting and hands the control loop the newest
// features frame that came since the last read (an older one it replaces is
// counted as superseded: the loop servos on the latest measurement), false
// if none came. The target frame, sent once before servoing, is kept for
// read_target().
//
// Byte port: as LinkJointEncoder's (read_byte never waits).
#pragma once

#include <cstdint>

#include "mppi_vs/platform/feature_link.hpp"

namespace mppi_vs::platform {

/// What the feature link saw; all counts since construction.
struct FeatureLinkStats {
  std::uint32_t frames = 0;      ///< features frames with a good CRC
  std::uint32_t delivered = 0;   ///< of those, handed to the loop
  std::uint32_t superseded = 0;  ///< replaced by a newer one before a read
  std::uint32_t bad_crc = 0;     ///< frame starts (features or target) whose CRC failed
  std::uint32_t targets = 0;     ///< target frames with a good CRC
};

/// kMaxBytesPerPoll bounds one poll(); the default is more than the line
/// carries in a period (230 bytes at 115200 baud and 20 ms).
template <class Uart, int kMaxBytesPerPoll = 256>
class LinkFeatureSensor {
 public:
  /// cam: the intrinsics that turn a pixel and its depth into cP.
  LinkFeatureSensor(Uart& uart, const CameraIntrinsics<float>& cam) : uart_(uart), cam_(cam) {}

  /// Takes the bytes waiting (at most kMaxBytesPerPoll).
  void poll() {
    for (int i = 0; i < kMaxBytesPerPoll; ++i) {
      std::uint8_t b = 0;
      if (!uart_.read_byte(b)) return;
      const auto e = features_.feed(b);
      const auto t = target_.feed(b);
      if (e == feature_link::FeaturesDecoder::Event::kBadCrc || t == feature_link::TargetDecoder::Event::kBadCrc)
        ++stats_.bad_crc;
      if (t == feature_link::TargetDecoder::Event::kFrame) {
        target_value_ = target_.target();
        seed_ = target_.seed();
        have_target_ = true;
        ++stats_.targets;
      }
      if (e != feature_link::FeaturesDecoder::Event::kFrame) continue;
      ++stats_.frames;
      if (pending_) ++stats_.superseded;
      frame_ = features_.frame(cam_);
      pending_ = true;
    }
  }

  /// The FeatureSensor port: the newest frame since the last read.
  bool read(FeatureFrame<float>& f) {
    poll();
    if (!pending_) return false;
    f = frame_;
    pending_ = false;
    ++stats_.delivered;
    return true;
  }

  /// The last target received and its seed, false if none has come.
  bool read_target(VisualTarget<float>& t, std::uint64_t& seed) {
    poll();
    if (!have_target_) return false;
    t = target_value_;
    seed = seed_;
    return true;
  }

  const FeatureLinkStats& stats() const { return stats_; }

 private:
  Uart& uart_;
  CameraIntrinsics<float> cam_;
  feature_link::FeaturesDecoder features_;
  feature_link::TargetDecoder target_;
  FeatureLinkStats stats_;
  FeatureFrame<float> frame_;
  VisualTarget<float> target_value_{};
  std::uint64_t seed_ = 0;
  bool pending_ = false, have_target_ = false;
};

}  // namespace mppi_vs::platform
