// libFuzzer target: the firmware's input path, feature frames to command.
// The input bytes become a short sequence of frames (every field, including
// NaN, infinities, huge values, masks, sequence numbers and stamps) fed
// through the control loop to MPPI-IBVS (bounds 0.5 / 0.3) and to C-IBVS.
// Whatever comes in, the command must be finite and within the bounds; any
// violation traps.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "fuzz_check.hpp"
#include "mppi_vs/firmware/classical.hpp"
#include "mppi_vs/firmware/control_loop.hpp"
#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/platform/ports.hpp"

using namespace mppi_vs;

namespace {

struct Bytes {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  template <class T>
  T take() {
    T v{};
    if (at + sizeof(T) <= size) std::memcpy(&v, data + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
};

struct FuzzClock {
  std::uint64_t t = 1'000'000'000;
  std::uint64_t now_ns() { return t += 1000; }
};

// A frame of the desired view, then each field overwritten from the bytes
// where a selector byte says so (so that mostly-valid frames are common).
FeatureFrame<float> frame_from(Bytes& b, const VisualTarget<float>& target, std::uint64_t now) {
  FeatureFrame<float> f;
  f.uv = target.uv;
  f.cP = target.cP;
  f.cMo = target.cdMo;
  f.sequence = b.take<std::uint32_t>();
  f.stamp_ns = now - (b.take<std::uint8_t>() * 1'000'000ull);
  const std::uint8_t select = b.take<std::uint8_t>();
  if (select & 1) f.visible_mask = b.take<std::uint8_t>();
  for (int i = 0; i < kNumPoints; ++i) {
    f.uv[i](0) += (select & 2) ? b.take<float>() : static_cast<float>(b.take<std::int8_t>());
    f.uv[i](1) += (select & 2) ? b.take<float>() : static_cast<float>(b.take<std::int8_t>());
    if (select & 4) f.cP[i](2) = b.take<float>();
    if (select & 8) f.cP[i](0) = b.take<float>();
  }
  if (select & 16) f.cMo.t(2) = b.take<float>();
  return f;
}

bool safe(const Vec6<float>& v, float v_max, float w_max) {
  for (int j = 0; j < 6; ++j)
    if (!std::isfinite(v(j)) || std::abs(v(j)) > (j < 3 ? v_max : w_max)) return false;
  return true;
}

template <class Controller>
void run(Controller& c, const std::uint8_t* data, std::size_t size, const VisualTarget<float>& target, float v_max,
         float w_max) {
  FuzzClock clock;
  platform::MailboxFeatureSensor<float> sensor;
  platform::LatchVelocityActuator<float> actuator;
  ControlLoop<float, Controller, FuzzClock, platform::MailboxFeatureSensor<float>,
              platform::LatchVelocityActuator<float>>
      loop(c, clock, sensor, actuator);
  Bytes b{data, size};
  for (int k = 0; k < 8 && b.at < size; ++k) {
    if (b.take<std::uint8_t>() & 1) sensor.post(frame_from(b, target, clock.t));
    const LoopTick<float> tick = loop.tick();
    if (!safe(tick.command, v_max, w_max))
      std::fprintf(stderr, "status %s command %g %g %g %g %g %g (bounds %g %g)\n", to_string(tick.status),
                   static_cast<double>(tick.command(0)), static_cast<double>(tick.command(1)),
                   static_cast<double>(tick.command(2)), static_cast<double>(tick.command(3)),
                   static_cast<double>(tick.command(4)), static_cast<double>(tick.command(5)),
                   static_cast<double>(v_max), static_cast<double>(w_max));
    FUZZ_CHECK(safe(tick.command, v_max, w_max) && safe(actuator.last(), v_max, w_max));
    FUZZ_CHECK(tick.status == Status::kOk || tick.status == Status::kDeadlineOverrun || tick.command.norm() == 0.0f);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const VisualTarget<float> target =
      make_target(paper_desired_pose_1<float>(), paper_object_points<float>(), CameraIntrinsics<float>::paper());
  static mppi::MppiController<mppi::IbvsModel, 32, 20> mppi_law;
  mppi::MppiParams p;
  p.set_bounds(0.5f, 0.3f);
  const mppi::IbvsModel m = mppi::make_ibvs_model(target, CameraIntrinsics<float>::paper());
  FUZZ_CHECK(mppi_law.configure(p, m, CameraIntrinsics<float>::paper()) == Status::kOk);
  run(mppi_law, data, size, target, 0.5f, 0.3f);

  ClassicalIbvs<float> classical;
  ClassicalParams<float> cp;
  FUZZ_CHECK(classical.configure(cp, target) == Status::kOk);
  run(classical, data, size, target, cp.v_max, cp.w_max);
  return 0;
}
