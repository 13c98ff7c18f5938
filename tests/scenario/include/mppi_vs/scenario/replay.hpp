// The built-in scenario of the firmware image: a recorded sequence of
// feature frames (and the twists the robot executed) that the controller
// replays on any target, hashing every commanded velocity. Equal hashes on
// x86-64, aarch64 and Cortex-M7 mean bit-identical commands.
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "mppi_vs/firmware/feature_frame.hpp"

namespace mppi_vs::scenario {

/// One recorded control period.
struct Step {
  float uv[2 * kNumPoints];  ///< pixels [px]
  float cP[3 * kNumPoints];  ///< points in the camera frame [m]
  float cRo[9];              ///< cMo rotation, row major
  float cto[3];              ///< cMo translation [m]
  float applied[6];          ///< twist the robot executed after this step's command [m/s, rad/s]
};

/// Points and pose from the flat arrays of a recording (rotation row major).
inline void unpack(const float* uv, const float* cP, const float* R, const float* t,
                   std::array<Vec2<float>, kNumPoints>& uv_out, std::array<Vec3<float>, kNumPoints>& cP_out,
                   Pose<float>& pose) {
  for (int i = 0; i < kNumPoints; ++i) {
    uv_out[i] = Vec2<float>(uv[2 * i], uv[2 * i + 1]);
    cP_out[i] = Vec3<float>(cP[3 * i], cP[3 * i + 1], cP[3 * i + 2]);
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) pose.R(r, c) = R[3 * r + c];
  pose.t = Vec3<float>(t[0], t[1], t[2]);
}

inline FeatureFrame<float> frame_of(const Step& s, std::uint32_t sequence) {
  FeatureFrame<float> f;
  f.sequence = sequence;
  unpack(s.uv, s.cP, s.cRo, s.cto, f.uv, f.cP, f.cMo);
  return f;
}

/// FNV-1a, 64 bit, over the bytes of the commands.
struct Fnv1a {
  std::uint64_t h = 0xCBF29CE484222325ull;
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001B3ull;
  }
};

struct ReplayResult {
  Status status = Status::kOk;  ///< first non-ok status, if any
  std::uint64_t hash = 0;       ///< FNV-1a of all commanded twists (float bits)
  int steps = 0;
  std::uint64_t max_step_ticks = 0;  ///< slowest step, in clock ticks
  std::uint64_t total_ticks = 0;
};

/// No joint port: replay_reading_joints() then calls no observe_joints.
struct NoJointSource {};
/// No actuator: the commands are only hashed.
struct NoCommandSink {
  void operator()(int, const Vec6<float>&) const {}
};

/// Replays n steps the way the control loop runs them: reset with the first
/// good period, then per period observe the previous executed twist and
/// step. clock() returns a tick count (any unit); the caller converts.
/// joints(k), unless NoJointSource, gives period k's joint reading [m, rad]
/// for observe_joints, or nullptr for none (the period then commands zero
/// with kNoJointReading, as the control loop does); it is called before the
/// period's clock starts, so waiting for a reading is not counted.
/// send(k, v) gets period k's command v [m/s, rad/s] (zero in a failed
/// period) after the period's clock stops, as an actuator port would.
template <class Controller, class Clock, class JointSource, class CommandSink = NoCommandSink>
ReplayResult replay_reading_joints(Controller& controller, const Step* steps, int n, Clock&& clock,
                                   JointSource&& joints, CommandSink&& send = CommandSink{}) {
  constexpr bool kReadsJoints = !std::is_same_v<std::decay_t<JointSource>, NoJointSource>;
  ReplayResult r;
  Fnv1a hash;
  bool started = false;
  for (int k = 0; k < n; ++k) {
    const FeatureFrame<float> f = frame_of(steps[k], static_cast<std::uint32_t>(k));
    const Vec6<double>* q = nullptr;
    if constexpr (kReadsJoints) q = joints(k);
    const std::uint64_t t0 = clock();
    if (started) controller.observe_applied_twist(Vec6<float>(Eigen::Map<const Vec6<float>>(steps[k - 1].applied)));
    Status s = Status::kOk;
    if constexpr (kReadsJoints) s = q ? controller.observe_joints(*q) : Status::kNoJointReading;
    if (s == Status::kOk && !started) started = (s = controller.reset(f)) == Status::kOk;
    Vec6<float> v = Vec6<float>::Zero();
    if (s == Status::kOk) s = controller.step(f, v);
    const std::uint64_t dt = clock() - t0;
    r.total_ticks += dt;
    if (dt > r.max_step_ticks) r.max_step_ticks = dt;
    if (s != Status::kOk && r.status == Status::kOk) r.status = s;
    send(k, v);
    hash.add(v.data(), sizeof(float) * 6);
    ++r.steps;
  }
  r.hash = hash.h;
  return r;
}

/// replay_reading_joints() with a constant joint reading, or none.
template <class Controller, class Clock>
ReplayResult replay(Controller& controller, const Step* steps, int n, Clock&& clock,
                    const Vec6<double>* joints = nullptr) {
  if (!joints) return replay_reading_joints(controller, steps, n, clock, NoJointSource{});
  return replay_reading_joints(controller, steps, n, clock, [joints](int) { return joints; });
}

}  // namespace mppi_vs::scenario
