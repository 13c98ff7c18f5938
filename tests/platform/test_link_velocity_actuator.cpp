// The command side of the joint link: the command frame (joint_link.hpp),
// the VelocityActuator port over it (link_velocity_actuator.hpp), and the
// host's strict reading of the board's output (check_board_output), with
// the board scenario replayed through both ports on this target.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "fake_uart.hpp"
#include "mppi_vs/firmware/control_loop.hpp"
#include "mppi_vs/platform/link_joint_encoder.hpp"
#include "mppi_vs/platform/link_velocity_actuator.hpp"
#include "mppi_vs/platform/ports.hpp"
#include "mppi_vs/scenario/configs.hpp"
#include "mppi_vs/scenario/joint_link_stream.hpp"
#include "mppi_vs/scenario/task113.inc"

using namespace mppi_vs;
namespace jl = platform::joint_link;

namespace {
using test::FakeUart;

Vec6<float> some_twist() { return (Vec6<float>() << 0.05f, -0.02f, 0.11f, 0.3f, -0.07f, 0.0f).finished(); }

std::vector<std::uint8_t> command(std::uint16_t seq, const Vec6<float>& v) {
  std::uint8_t f[jl::kCommandBytes];
  jl::encode_command(seq, v, f);
  return {f, f + jl::kCommandBytes};
}
std::vector<std::uint8_t> request(std::uint16_t seq) {
  std::uint8_t f[jl::kRequestBytes];
  jl::encode_request(seq, f);
  return {f, f + jl::kRequestBytes};
}
void append(std::vector<std::uint8_t>& to, const std::vector<std::uint8_t>& f) {
  to.insert(to.end(), f.begin(), f.end());
}

// Bit patterns, not values: NaN and -0 must come through as they were.
bool same_bits(const Vec6<float>& a, const Vec6<float>& b) {
  for (int i = 0; i < 6; ++i) {
    std::uint32_t x = 0, y = 0;
    std::memcpy(&x, &a(i), 4);
    std::memcpy(&y, &b(i), 4);
    if (x != y) return false;
  }
  return true;
}

// The commands in a byte stream, in order, and the bad CRCs met.
struct Commands {
  std::vector<std::uint16_t> seqs;
  std::vector<Vec6<float>> twists;
  int bad_crc = 0;
};
Commands decode(const std::vector<std::uint8_t>& bytes, jl::CommandDecoder& d) {
  Commands out;
  for (const std::uint8_t b : bytes) {
    const auto e = d.feed(b);
    out.bad_crc += e == jl::CommandDecoder::Event::kBadCrc;
    if (e != jl::CommandDecoder::Event::kFrame) continue;
    out.seqs.push_back(d.sequence());
    out.twists.push_back(d.twist());
  }
  return out;
}
}  // namespace

// 1.0f is 0x3F800000 and -2.5f 0xC0200000, little-endian on the line.
TEST(JointLink, CommandFramesHaveTheDocumentedLayout) {
  const auto f = command(0x0102, (Vec6<float>() << 1.0f, -2.5f, 1.0f, -2.5f, 1.0f, -2.5f).finished());
  ASSERT_EQ(f.size(), 31u);
  const std::uint8_t head[] = {0xA5, 0x5A, 0x02, 0x02, 0x01};
  EXPECT_EQ(std::memcmp(f.data(), head, 5), 0);
  const std::uint8_t one[] = {0x00, 0x00, 0x80, 0x3F}, minus_2_5[] = {0x00, 0x00, 0x20, 0xC0};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(std::memcmp(f.data() + 5 + 4 * i, i % 2 ? minus_2_5 : one, 4), 0) << i;
  EXPECT_EQ(f[29] | (f[30] << 8), jl::crc16(f.data() + 2, 27));
}

// The twist's exact bits, also ones the robot must refuse; the requests and
// answers sharing the line are not commands (they count as dropped bytes).
TEST(JointLink, CommandDecoderTakesOnlyCommandsWithTheirBits) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const Vec6<float> odd = (Vec6<float>() << -0.0f, 1e-45f, nan, -inf, 3e38f, -1.5f).finished();
  std::vector<std::uint8_t> bytes = request(4);
  append(bytes, command(65535, some_twist()));
  std::uint8_t a[jl::kAnswerBytes];
  jl::encode_answer(4, Vec6<double>::Constant(0.25), jl::no_odometry(), a);
  bytes.insert(bytes.end(), a, a + jl::kAnswerBytes);
  append(bytes, command(0, odd));
  jl::CommandDecoder d;
  const Commands got = decode(bytes, d);
  ASSERT_EQ(got.seqs.size(), 2u);
  EXPECT_EQ(got.seqs[0], 65535);
  EXPECT_EQ(got.seqs[1], 0);
  EXPECT_TRUE(same_bits(got.twists[0], some_twist()));
  EXPECT_TRUE(same_bits(got.twists[1], odd));
  EXPECT_EQ(got.bad_crc, 0);
  EXPECT_EQ(d.dropped_bytes(), static_cast<std::uint32_t>(jl::kRequestBytes + jl::kAnswerBytes));
}

// Any one flipped bit of a command: never delivered, and the next one is.
TEST(JointLink, EverySingleBitErrorOfACommandIsRejected) {
  const auto bad = command(1, some_twist()), good = command(2, -some_twist());
  for (int bit = 0; bit < 8 * jl::kCommandBytes; ++bit) {
    auto bytes = bad;
    bytes[static_cast<std::size_t>(bit / 8)] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    append(bytes, good);
    jl::CommandDecoder d;
    const Commands got = decode(bytes, d);
    ASSERT_EQ(got.seqs.size(), 1u) << bit;
    EXPECT_EQ(got.seqs[0], 2) << bit;
    EXPECT_TRUE(same_bits(got.twists[0], -some_twist())) << bit;
    EXPECT_EQ(got.bad_crc, bit >= 24 ? 1 : 0) << bit;
  }
}

// Numbers count every send; a refused frame leaves nothing on the line and
// a gap in the numbers; a non-finite command goes out as zero.
TEST(LinkVelocityActuator, SendsNumberedCommandsAndZeroForNonFinite) {
  FakeUart uart;
  platform::LinkVelocityActuator<FakeUart> act(uart);
  act.start();
  act.send(some_twist());
  uart.refuse = true;
  act.send(2.0f * some_twist());
  uart.refuse = false;
  Vec6<float> v = some_twist();
  v(4) = std::numeric_limits<float>::quiet_NaN();
  act.send(v);
  EXPECT_TRUE(same_bits(act.applied(), Vec6<float>::Zero()));
  act.send(-some_twist());
  EXPECT_TRUE(same_bits(act.applied(), -some_twist()));
  EXPECT_TRUE(same_bits(act.last(), -some_twist()));
  EXPECT_EQ(act.stats().sent, 3u);
  EXPECT_EQ(act.stats().dropped, 1u);
  EXPECT_EQ(act.stats().non_finite, 1u);
  jl::CommandDecoder d;
  const Commands got = decode(uart.tx, d);
  ASSERT_EQ(got.seqs, (std::vector<std::uint16_t>{0, 2, 3}));
  EXPECT_TRUE(same_bits(got.twists[0], some_twist()));
  EXPECT_TRUE(same_bits(got.twists[1], Vec6<float>::Zero()));
  EXPECT_TRUE(same_bits(got.twists[2], -some_twist()));
  EXPECT_EQ(uart.tx.size(), 3u * jl::kCommandBytes);
  act.start();
  EXPECT_EQ(act.stats().sent, 0u);
  act.send(some_twist());
  EXPECT_EQ(uart.tx[uart.tx.size() - jl::kCommandBytes + 3], 0);  // number 0 again
}

// The strict reader on an output built here: request 0, then per period the
// next request and the command. Its hash is FNV-1a over the float bits.
TEST(BoardOutput, StrictReaderTakesTheScenarioOrderAndNothingElse) {
  constexpr int n = 3;
  std::vector<std::uint8_t> out = request(0);
  scenario::Fnv1a h;
  for (int k = 0; k < n; ++k) {
    const Vec6<float> v = static_cast<float>(k + 1) * some_twist();
    append(out, request(static_cast<std::uint16_t>(k + 1)));
    append(out, command(static_cast<std::uint16_t>(k), v));
    h.add(v.data(), 24);
  }
  const auto c = scenario::check_board_output(out.data(), out.size(), n);
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_EQ(c.requests, 4);
  EXPECT_EQ(c.commands, 3);
  EXPECT_EQ(c.command_hash, h.h);

  auto flipped = out;
  flipped[7 + 7 + 10] ^= 0x04;  // inside command 0
  EXPECT_FALSE(scenario::check_board_output(flipped.data(), flipped.size(), n).ok);
  EXPECT_EQ(scenario::check_board_output(flipped.data(), flipped.size(), n).error_at, 14u);
  auto extra = out;
  extra.push_back(0x00);
  EXPECT_FALSE(scenario::check_board_output(extra.data(), extra.size(), n).ok);
  EXPECT_FALSE(scenario::check_board_output(out.data(), out.size() - 1, n).ok);
  std::vector<std::uint8_t> swapped = request(0);  // command 0 before request 1
  append(swapped, command(0, some_twist()));
  append(swapped, request(1));
  EXPECT_FALSE(scenario::check_board_output(swapped.data(), swapped.size(), 1).ok);
  std::vector<std::uint8_t> skipped = request(0);  // request 1 numbered 2
  append(skipped, request(2));
  append(skipped, command(0, some_twist()));
  EXPECT_FALSE(scenario::check_board_output(skipped.data(), skipped.size(), 1).ok);
}

// The board image's scenario on this target, both ports on one byte port:
// what goes out reads back, strictly, as the replay's commands bit for bit.
TEST(BoardOutput, TheScenarioCommandsLeaveOnTheLineBitForBit) {
  FakeUart uart;
  scenario::write_joint_link_answers(kTask113Steps, scenario::joint_term_reading(),
                                     [&](std::uint8_t b) { uart.rx.push_back(b); });
  platform::LinkJointEncoder<FakeUart> enc(uart);
  platform::LinkVelocityActuator<FakeUart> act(uart);
  enc.start();
  act.start();
  auto c = std::make_unique<scenario::EmbeddedController>();
  ASSERT_EQ(scenario::configure_ibvs_case0(*c, kTask113Target, true), Status::kOk);
  Vec6<double> q = Vec6<double>::Zero();
  const auto r = scenario::replay_reading_joints(
      *c, kTask113, kTask113Steps, [] { return std::uint64_t{0}; },
      [&](int) -> const Vec6<double>* { return enc.read(q) ? &q : nullptr; },
      [&](int, const Vec6<float>& v) { act.send(v); });
  EXPECT_EQ(r.hash, kTask113HashJointTerm);
  EXPECT_EQ(act.stats().sent, static_cast<std::uint32_t>(kTask113Steps));
  const auto out = scenario::check_board_output(uart.tx.data(), uart.tx.size(), kTask113Steps);
  ASSERT_TRUE(out.ok) << out.error << " at " << out.error_at;
  EXPECT_EQ(out.requests, kTask113Steps + 1);
  EXPECT_EQ(out.commands, kTask113Steps);
  EXPECT_EQ(out.command_hash, kTask113HashJointTerm);
}

// In the real control loop the safe command of a period without a good
// answer goes on the line too, as a zero twist, between two real ones.
TEST(BoardOutput, TheControlLoopSendsZeroInAPeriodWithoutAGoodAnswer) {
  struct ZeroClock {
    std::uint64_t now_ns() const { return 0; }
  };
  using Encoder = platform::LinkJointEncoder<FakeUart>;
  using Actuator = platform::LinkVelocityActuator<FakeUart>;
  using Loop = ControlLoop<float, scenario::EmbeddedController, ZeroClock, platform::MailboxFeatureSensor<float>,
                           Actuator, Encoder>;
  auto c = std::make_unique<scenario::EmbeddedController>();
  ASSERT_EQ(scenario::configure_ibvs_case0(*c, kTask113Target, true), Status::kOk);
  ZeroClock clock;
  platform::MailboxFeatureSensor<float> sensor;
  FakeUart uart;
  Actuator act(uart);
  Encoder enc(uart);
  Loop loop(*c, clock, sensor, act, enc);
  enc.start();
  act.start();
  for (int k = 0; k < 3; ++k) {
    std::uint8_t a[jl::kAnswerBytes];
    jl::encode_answer(static_cast<std::uint16_t>(k), scenario::joint_term_reading(), jl::no_odometry(), a);
    if (k == 1) a[20] ^= 0x10;
    uart.queue(a, jl::kAnswerBytes);
    sensor.post(scenario::frame_of(kTask113[k], static_cast<std::uint32_t>(k + 1)));
    EXPECT_EQ(loop.tick().status, k == 1 ? Status::kNoJointReading : Status::kOk) << k;
  }
  jl::CommandDecoder d;
  const Commands got = decode(uart.tx, d);
  ASSERT_EQ(got.seqs, (std::vector<std::uint16_t>{0, 1, 2}));
  EXPECT_TRUE(same_bits(got.twists[1], Vec6<float>::Zero()));
  EXPECT_GT(got.twists[0].norm(), 0.0f);
  EXPECT_GT(got.twists[2].norm(), 0.0f);
}
