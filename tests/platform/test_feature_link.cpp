// The feature link (feature_link.hpp), its FeatureSensor port
// (link_feature_sensor.hpp) over a fake UART, the control loop's statuses
// for bad frames that pass the link, and the odometry actuator
// (link_velocity_actuator.hpp) that takes the executed twist from the joint
// answers.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

#include "fake_uart.hpp"
#include "mppi_vs/firmware/control_loop.hpp"
#include "mppi_vs/platform/link_feature_sensor.hpp"
#include "mppi_vs/platform/link_joint_encoder.hpp"
#include "mppi_vs/platform/link_velocity_actuator.hpp"
#include "mppi_vs/platform/ports.hpp"

using namespace mppi_vs;
namespace fl = platform::feature_link;
namespace jl = platform::joint_link;

namespace {
using test::FakeUart;
using Sensor = platform::LinkFeatureSensor<FakeUart>;

FeatureFrame<float> some_frame(std::uint32_t seq) {
  FeatureFrame<float> f;
  f.sequence = seq;
  f.stamp_ns = 0x0123456789ABCDEFull;
  f.visible_mask = 0xBu;
  const float uv[8] = {101.5f, 88.25f, 540.0f, 90.125f, 530.75f, 400.5f, 99.0f, 390.0f};
  for (int i = 0; i < kNumPoints; ++i) {
    f.uv[i] = Vec2<float>(uv[2 * i], uv[2 * i + 1]);
    f.cP[i] = Vec3<float>(0.1f * static_cast<float>(i), -0.05f, 0.6f + 0.1f * static_cast<float>(i));
  }
  return f;
}

std::vector<std::uint8_t> features(const FeatureFrame<float>& f) {
  std::uint8_t b[fl::kFeaturesBytes];
  fl::encode_features(f, b);
  return {b, b + fl::kFeaturesBytes};
}

bool same_bits(float a, float b) {
  std::uint32_t x = 0, y = 0;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}
}  // namespace

TEST(FeatureLink, FramesHaveTheDocumentedLayout) {
  const auto f = features(some_frame(0x12345u));
  ASSERT_EQ(f.size(), 64u);
  const std::uint8_t head[] = {0xA5, 0x5A, 0x12, 0x45, 0x23, 0xEF, 0xCD, 0xAB, 0x89, 0x67, 0x45, 0x23, 0x01, 0x0B};
  EXPECT_EQ(std::memcmp(f.data(), head, sizeof head), 0);
  // u0 = 101.5 is 0x42CB0000; Z0 = 0.6f follows the eight pixels.
  const std::uint8_t u0[] = {0x00, 0x00, 0xCB, 0x42};
  EXPECT_EQ(std::memcmp(f.data() + 14, u0, 4), 0);
  float z0 = 0.0f;
  std::uint32_t bits = 0;
  for (int i = 0; i < 4; ++i) bits |= static_cast<std::uint32_t>(f[46 + static_cast<std::size_t>(i)]) << (8 * i);
  std::memcpy(&z0, &bits, 4);
  EXPECT_TRUE(same_bits(z0, 0.6f));
  EXPECT_EQ(f[62] | (f[63] << 8), platform::link::crc16(f.data() + 2, 60));

  std::uint8_t t[fl::kTargetBytes];
  fl::encode_target(VisualTarget<float>{}, 0x0102030405060708ull, t);
  EXPECT_EQ(t[2], 0x11);
  const std::uint8_t seed[] = {0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01};
  EXPECT_EQ(std::memcmp(t + 133, seed, 8), 0);
  EXPECT_EQ(t[141] | (t[142] << 8), platform::link::crc16(t + 2, 139));
}

// The controller gets the pixels and depths with their exact bits, NaN
// included; cP is rebuilt from them through the sensor's camera.
TEST(FeatureLink, TheSensorRebuildsTheFrameFromPixelsAndDepths) {
  FeatureFrame<float> sent = some_frame(70000u);
  sent.uv[2](1) = std::numeric_limits<float>::quiet_NaN();
  sent.cP[3](2) = -0.0f;
  FakeUart uart;
  const auto b = features(sent);
  uart.queue(b.data(), static_cast<int>(b.size()));
  const auto cam = CameraIntrinsics<float>::paper();
  Sensor sensor(uart, cam);
  FeatureFrame<float> got;
  ASSERT_TRUE(sensor.read(got));
  EXPECT_EQ(got.sequence, 70000u & 0xFFFFu);
  EXPECT_EQ(got.stamp_ns, sent.stamp_ns);
  EXPECT_EQ(got.visible_mask, 0xBu);
  for (int i = 0; i < kNumPoints; ++i) {
    for (int j = 0; j < 2; ++j) EXPECT_TRUE(same_bits(got.uv[i](j), sent.uv[i](j))) << i << j;
    EXPECT_TRUE(same_bits(got.cP[i](2), sent.cP[i](2))) << i;
    if (i == 2) continue;  // a NaN pixel gives a NaN point
    const float x = (sent.uv[i](0) - cam.u0) / cam.fu, y = (sent.uv[i](1) - cam.v0) / cam.fv;
    EXPECT_FLOAT_EQ(got.cP[i](0), x * sent.cP[i](2));
    EXPECT_FLOAT_EQ(got.cP[i](1), y * sent.cP[i](2));
  }
  EXPECT_TRUE(got.cMo.R.isIdentity());
  EXPECT_FALSE(sensor.read(got));  // handed over once
}

TEST(FeatureLink, TheTargetArrivesWithItsBits) {
  VisualTarget<float> t;
  for (int i = 0; i < kNumPoints; ++i) {
    t.uv[i] = Vec2<float>(100.0f + static_cast<float>(i), 200.5f);
    t.cP[i] = Vec3<float>(0.1f, -0.1f * static_cast<float>(i), 0.75f);
  }
  t.cdMo.R << 0.0f, -1.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f;
  t.cdMo.t = Vec3<float>(0.01f, -0.02f, 0.75f);
  std::uint8_t b[fl::kTargetBytes];
  fl::encode_target(t, 1001u, b);
  FakeUart uart;
  uart.queue(b, fl::kTargetBytes);
  Sensor sensor(uart, CameraIntrinsics<float>::paper());
  VisualTarget<float> got{};
  std::uint64_t got_seed = 0;
  FeatureFrame<float> f;
  EXPECT_FALSE(sensor.read(f));  // a target is not a frame
  ASSERT_TRUE(sensor.read_target(got, got_seed));
  EXPECT_EQ(got_seed, 1001u);
  for (int i = 0; i < kNumPoints; ++i) {
    EXPECT_EQ(got.uv[i], t.uv[i]);
    EXPECT_EQ(got.cP[i], t.cP[i]);
  }
  EXPECT_EQ(got.cdMo.R, t.cdMo.R);
  EXPECT_EQ(got.cdMo.t, t.cdMo.t);
  EXPECT_EQ(sensor.stats().targets, 1u);
}

// Any one flipped bit (CRC-16 detects every single-bit error): that frame
// is never delivered, and the good frame behind it is.
TEST(FeatureLink, EverySingleBitErrorIsRejectedAndTheNextFrameTaken) {
  const auto bad = features(some_frame(1)), good = features(some_frame(2));
  for (int bit = 0; bit < 8 * fl::kFeaturesBytes; ++bit) {
    FakeUart uart;
    auto bytes = bad;
    bytes[static_cast<std::size_t>(bit / 8)] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    bytes.insert(bytes.end(), good.begin(), good.end());
    uart.queue(bytes.data(), static_cast<int>(bytes.size()));
    Sensor sensor(uart, CameraIntrinsics<float>::paper());
    FeatureFrame<float> got;
    ASSERT_TRUE(sensor.read(got)) << bit;
    EXPECT_EQ(got.sequence, 2u) << bit;
    EXPECT_EQ(sensor.stats().frames, 1u) << bit;
    EXPECT_EQ(sensor.stats().bad_crc, bit >= 24 ? 1u : 0u) << bit;  // past sync and type, a frame start stays
  }
}

// Two frames between reads: the loop gets the newer; none: no frame.
TEST(FeatureLink, AReadTakesTheNewestFrame) {
  FakeUart uart;
  Sensor sensor(uart, CameraIntrinsics<float>::paper());
  FeatureFrame<float> got;
  EXPECT_FALSE(sensor.read(got));
  for (std::uint32_t seq : {5u, 6u}) {
    const auto b = features(some_frame(seq));
    uart.queue(b.data(), static_cast<int>(b.size()));
  }
  ASSERT_TRUE(sensor.read(got));
  EXPECT_EQ(got.sequence, 6u);
  EXPECT_EQ(sensor.stats().superseded, 1u);
  EXPECT_EQ(sensor.stats().delivered, 1u);
  EXPECT_FALSE(sensor.read(got));
}

namespace {
// A controller that commands a fixed twist whenever it is asked.
struct FixedController {
  Status reset(const FeatureFrame<float>&) { return Status::kOk; }
  Status step(const FeatureFrame<float>&, Vec6<float>& v, const Deadline&) {
    v = Vec6<float>::Constant(0.01f);
    return Status::kOk;
  }
  void observe_applied_twist(const Vec6<float>&) {}
};
struct ZeroClock {
  std::uint64_t now_ns() const { return 0; }
};
}  // namespace

// What passes the link but cannot be used gets the loop's statuses and the
// zero command: a non-finite value, a depth that is not positive, a
// repeated number; a good frame after them is servoed on.
TEST(FeatureLink, BadFramesThatPassTheLinkGetTheLoopsStatusesAndZero) {
  FakeUart uart;
  Sensor sensor(uart, CameraIntrinsics<float>::paper());
  FixedController c;
  ZeroClock clock;
  platform::LatchVelocityActuator<float> actuator;
  ControlLoop<float, FixedController, ZeroClock, Sensor, platform::LatchVelocityActuator<float>> loop(c, clock, sensor,
                                                                                                      actuator);
  const auto send = [&uart](const FeatureFrame<float>& f) {
    FeatureFrame<float> g = f;
    g.stamp_ns = 0;
    g.visible_mask = FeatureFrame<float>::kAllVisible;
    const auto b = features(g);
    uart.queue(b.data(), static_cast<int>(b.size()));
  };
  FeatureFrame<float> nan_pixel = some_frame(1), bad_depth = some_frame(2);
  nan_pixel.uv[1](0) = std::numeric_limits<float>::infinity();
  bad_depth.cP[0](2) = 0.0f;
  const std::pair<FeatureFrame<float>, Status> cases[] = {{nan_pixel, Status::kNonFiniteInput},
                                                          {bad_depth, Status::kInvalidDepth},
                                                          {some_frame(3), Status::kOk},
                                                          {some_frame(3), Status::kStaleFrame},
                                                          {some_frame(4), Status::kOk}};
  for (const auto& [frame, want] : cases) {
    send(frame);
    const LoopTick<float> t = loop.tick();
    EXPECT_EQ(t.status, want) << frame.sequence;
    EXPECT_EQ(t.command, want == Status::kOk ? Vec6<float>::Constant(0.01f) : Vec6<float>::Zero());
  }
  EXPECT_EQ(loop.tick().status, Status::kNoFrame);
}

// applied() is the joint controller's odometry when the outstanding answer
// has it, else the last command sent (ports.hpp's rule without feedback).
TEST(OdometryLinkActuator, AppliedIsTheReportedTwistElseTheLastCommand) {
  FakeUart uart;
  platform::LinkJointEncoder<FakeUart> encoder(uart);
  platform::OdometryLinkActuator<FakeUart, platform::LinkJointEncoder<FakeUart>> actuator(uart, encoder);
  encoder.start();
  actuator.start();
  const Vec6<float> cmd = Vec6<float>::Constant(0.02f), executed = Vec6<float>::Constant(0.015f);
  actuator.send(cmd);
  EXPECT_EQ(actuator.applied(), cmd);  // no answer yet
  std::uint8_t a[jl::kAnswerBytes];
  jl::encode_answer(0, Vec6<double>::Zero(), executed, a);
  uart.queue(a, jl::kAnswerBytes);
  encoder.poll();
  EXPECT_EQ(actuator.applied(), executed);
  Vec6<double> q;
  ASSERT_TRUE(encoder.read(q));
  jl::encode_answer(1, Vec6<double>::Zero(), jl::no_odometry(), a);
  uart.queue(a, jl::kAnswerBytes);
  encoder.poll();
  EXPECT_EQ(actuator.applied(), cmd);  // no odometry
  // The report follows the command with its number, status and time.
  actuator.report(Status::kDeadlineOverrun, Status::kOk, PredictionReport{}, 0x1'0000'0005ull);
  jl::ReportDecoder d;
  jl::ReportDecoder::Event e = jl::ReportDecoder::Event::kNone;
  for (const std::uint8_t b : uart.tx)
    if (d.feed(b) == jl::ReportDecoder::Event::kFrame) e = jl::ReportDecoder::Event::kFrame;
  ASSERT_EQ(e, jl::ReportDecoder::Event::kFrame);
  EXPECT_EQ(d.sequence(), 0);
  EXPECT_EQ(d.report().status, static_cast<std::uint8_t>(Status::kDeadlineOverrun));
  EXPECT_EQ(d.report().compute_ns, 0xFFFFFFFFu);  // saturated
  EXPECT_EQ(actuator.stats().reports, 1u);
}
