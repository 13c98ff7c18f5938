// The feature link: the serial protocol from the vision side (a tracker, or
// the host simulator's camera) to the controller board. Once, before
// servoing, the vision side sends the target, the features taught at the
// desired pose, with the seed of the controller's random streams (so that a
// run is reproducible from the host); then one features frame per camera frame, numbered by the
// camera's frame counter (u16, wrapping after 21.8 min at 50 Hz), so that the
// board's frame guard can tell a repeated frame (kStaleFrame). The board
// never answers on this link: what it did goes back on the joint link's
// reports (joint_link.hpp).
//
// Frames (the framing and CRC of link_frame.hpp):
//   target    A5 5A 11 0(u16) s*: u,v x4, cP x4 (x, y, z), cdRo (row major), cdto, seed(u64)  crc  143 bytes
//   features  A5 5A 12 seq(u16) stamp_ns(u64) mask(u8) u,v x4, Z x4                  crc   64 bytes
// Every value binary32 but seed, stamp_ns and mask: pixels [px], points [m], the
// desired object pose in the camera frame (rotation, translation [m]);
// stamp_ns the capture time on the control loop's clock [ns], mask bit i
// set when point i is tracked, Z the depths of the four points [m] (the
// image-based schemes' depths at start; the CASE #0 estimate propagates
// them). The link carries what the image-based schemes use, so a 3D scheme
// on the board would need a pose frame of its own.
//
// The receiver checks nothing but the framing: a value that is not finite,
// a depth that is not positive or a repeated number reaches the control
// loop's frame guard, which gives it its status (kNonFiniteInput,
// kInvalidDepth, kStaleFrame) and the safe command.
//
// Per frame the line carries 64 bytes, 5.6 ms of the 20 ms period at 115200
// baud. Pure byte handling: no clock, no I/O, no allocation.
#pragma once

#include <cstdint>

#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/platform/link_frame.hpp"

namespace mppi_vs::platform::feature_link {

inline constexpr std::uint8_t kTypeTarget = 0x11, kTypeFeatures = 0x12;
inline constexpr int kTargetBytes = link::kFrameOverheadBytes + 4 * (2 * kNumPoints + 3 * kNumPoints + 9 + 3) + 8;
inline constexpr int kFeaturesBytes = link::kFrameOverheadBytes + 8 + 1 + 4 * (2 * kNumPoints + kNumPoints);
static_assert(kTargetBytes == 143 && kFeaturesBytes == 64, "the layout in the header comment");

namespace detail {
// n floats from p to out, little-endian binary32; returns the byte after.
inline std::uint8_t* put_floats(std::uint8_t* out, const float* p, int n) {
  for (int i = 0; i < n; ++i) link::detail::put_le(out + 4 * i, p[i]);
  return out + 4 * n;
}
inline const std::uint8_t* get_floats(const std::uint8_t* in, float* p, int n) {
  for (int i = 0; i < n; ++i) p[i] = link::detail::get_le<float>(in + 4 * i);
  return in + 4 * n;
}
}  // namespace detail

/// The target frame of s*, with the controller's seed.
inline void encode_target(const VisualTarget<float>& t, std::uint64_t seed, std::uint8_t (&out)[kTargetBytes]) {
  std::uint8_t* p = out + link::kHeaderBytes;
  for (int i = 0; i < kNumPoints; ++i) p = detail::put_floats(p, t.uv[i].data(), 2);
  for (int i = 0; i < kNumPoints; ++i) p = detail::put_floats(p, t.cP[i].data(), 3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p = detail::put_floats(p, &t.cdMo.R(r, c), 1);
  p = detail::put_floats(p, t.cdMo.t.data(), 3);
  link::detail::put_le(p, seed);
  link::detail::seal(out, kTargetBytes, kTypeTarget, 0);
}

/// The features frame of f: its number (the low 16 bits of f.sequence), its
/// capture time, mask, pixels and the depths of f.cP.
inline void encode_features(const FeatureFrame<float>& f, std::uint8_t (&out)[kFeaturesBytes]) {
  std::uint8_t* p = out + link::kHeaderBytes;
  link::detail::put_le(p, f.stamp_ns);
  p[8] = static_cast<std::uint8_t>(f.visible_mask & FeatureFrame<float>::kAllVisible);
  p += 9;
  for (int i = 0; i < kNumPoints; ++i) p = detail::put_floats(p, f.uv[i].data(), 2);
  for (int i = 0; i < kNumPoints; ++i) p = detail::put_floats(p, &f.cP[i](2), 1);
  link::detail::seal(out, kFeaturesBytes, kTypeFeatures, static_cast<std::uint16_t>(f.sequence & 0xFFFFu));
}

/// The board's side: target frames.
class TargetDecoder : public link::FrameDecoder<kTypeTarget, kTargetBytes> {
 public:
  VisualTarget<float> target() const {
    VisualTarget<float> t;
    const std::uint8_t* p = payload();
    for (int i = 0; i < kNumPoints; ++i) p = detail::get_floats(p, t.uv[i].data(), 2);
    for (int i = 0; i < kNumPoints; ++i) p = detail::get_floats(p, t.cP[i].data(), 3);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) p = detail::get_floats(p, &t.cdMo.R(r, c), 1);
    detail::get_floats(p, t.cdMo.t.data(), 3);
    return t;
  }
  std::uint64_t seed() const { return link::detail::get_le<std::uint64_t>(payload() + kPayloadBytes - 8); }
};

/// The board's side: features frames. frame() rebuilds the controller's
/// FeatureFrame: each point cP = Z (x, y, 1) from its pixel through cam (the
/// image-based schemes read only its depth), cMo the identity (unused).
class FeaturesDecoder : public link::FrameDecoder<kTypeFeatures, kFeaturesBytes> {
 public:
  FeatureFrame<float> frame(const CameraIntrinsics<float>& cam) const {
    FeatureFrame<float> f;
    const std::uint8_t* p = payload();
    f.sequence = sequence();
    f.stamp_ns = link::detail::get_le<std::uint64_t>(p);
    f.visible_mask = p[8];
    p += 9;
    for (int i = 0; i < kNumPoints; ++i) p = detail::get_floats(p, f.uv[i].data(), 2);
    for (int i = 0; i < kNumPoints; ++i) {
      float z = 0.0f;
      p = detail::get_floats(p, &z, 1);
      const Vec2<float> xy = cam.normalized_from_pixel(f.uv[i]);
      f.cP[i] = Vec3<float>(xy(0) * z, xy(1) * z, z);
    }
    f.cMo = Pose<float>::identity();
    return f;
  }
};

}  // namespace mppi_vs::platform::feature_link
