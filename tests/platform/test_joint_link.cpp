// The joint link (joint_link.hpp), its JointEncoder port
// (link_joint_encoder.hpp) over a fake UART, and the board scenario's stream
// (joint_link_stream.hpp) replayed through the port on this target.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "fake_uart.hpp"
#include "mppi_vs/firmware/control_loop.hpp"
#include "mppi_vs/platform/link_joint_encoder.hpp"
#include "mppi_vs/platform/ports.hpp"
#include "mppi_vs/scenario/configs.hpp"
#include "mppi_vs/scenario/joint_link_stream.hpp"
#include "mppi_vs/scenario/task113.inc"

using namespace mppi_vs;
namespace jl = platform::joint_link;

namespace {
using test::FakeUart;

Vec6<double> some_joints() { return (Vec6<double>() << 0.31, -0.12, 0.05, 1.2, -0.4, 2.9).finished(); }

std::vector<std::uint8_t> answer(std::uint16_t seq, const Vec6<double>& q) {
  std::uint8_t f[jl::kAnswerBytes];
  jl::encode_answer(seq, q, jl::no_odometry(), f);
  return {f, f + jl::kAnswerBytes};
}

// Feeds the bytes; the answers decoded, in order.
struct Decoded {
  std::vector<std::uint16_t> seqs;
  std::vector<Vec6<double>> joints;
  int bad_crc = 0;
};
Decoded decode(jl::AnswerDecoder& d, const std::vector<std::uint8_t>& bytes) {
  Decoded out;
  for (const std::uint8_t b : bytes) {
    const auto e = d.feed(b);
    if (e == jl::AnswerDecoder::Event::kBadCrc) ++out.bad_crc;
    if (e != jl::AnswerDecoder::Event::kFrame) continue;
    out.seqs.push_back(d.sequence());
    out.joints.push_back(d.joints());
  }
  return out;
}

bool same_bits(const Vec6<double>& a, const Vec6<double>& b) {
  for (int i = 0; i < 6; ++i) {
    std::uint64_t x = 0, y = 0;
    std::memcpy(&x, &a(i), 8);
    std::memcpy(&y, &b(i), 8);
    if (x != y) return false;
  }
  return true;
}
}  // namespace

// The catalogue check value of CRC-16/CCITT-FALSE (the CRC of "123456789").
TEST(JointLink, CrcIsCcittFalse) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(jl::crc16(check, 9), 0x29B1);
  EXPECT_EQ(jl::crc16(check, 0), 0xFFFF);
  EXPECT_EQ(jl::crc16(check + 4, 5, jl::crc16(check, 4)), 0x29B1);  // continued
}

TEST(JointLink, FramesHaveTheDocumentedLayout) {
  std::uint8_t req[jl::kRequestBytes];
  jl::encode_request(0x1234, req);
  const std::uint8_t head[] = {0xA5, 0x5A, 0x01, 0x34, 0x12};
  EXPECT_EQ(std::memcmp(req, head, 5), 0);
  EXPECT_EQ(req[5] | (req[6] << 8), jl::crc16(req + 2, 3));
  // 1.0 is 0x3FF0000000000000: little-endian, its last byte 0x3F.
  const auto f = answer(7, Vec6<double>::Constant(1.0));
  ASSERT_EQ(f.size(), 79u);
  EXPECT_EQ(f[2], 0x81);
  EXPECT_EQ(f[3], 7);
  EXPECT_EQ(f[4], 0);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) EXPECT_EQ(f[5 + 8 * i + j], 0x00);
    EXPECT_EQ(f[5 + 8 * i + 6], 0xF0);
    EXPECT_EQ(f[5 + 8 * i + 7], 0x3F);
  }
  // The executed twist after the joints: NaN (no odometry) is 0x7FC00000.
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(f[53 + 4 * i + 2], 0xC0);
    EXPECT_EQ(f[53 + 4 * i + 3], 0x7F);
  }
  EXPECT_EQ(f[77] | (f[78] << 8), jl::crc16(f.data() + 2, 75));
  // The report: the status byte, the frame's, the prediction's four (frame
  // age, predicted and gated masks, periods bridged), then the compute time,
  // little-endian.
  std::uint8_t rep[jl::kReportBytes];
  jl::Report sent;
  sent.status = 17;
  sent.frame_status = 9;
  sent.prediction.frame_age = 3;
  sent.prediction.predicted_mask = 0x2;
  sent.prediction.gated_mask = 0x8;
  sent.prediction.periods_bridged = 5;
  sent.compute_ns = 0x01020304u;
  jl::encode_report(0xBEEF, sent, rep);
  const std::uint8_t rep_head[] = {0xA5, 0x5A, 0x03, 0xEF, 0xBE, 17, 9, 3, 0x2, 0x8, 5, 0x04, 0x03, 0x02, 0x01};
  EXPECT_EQ(std::memcmp(rep, rep_head, 15), 0);
  EXPECT_EQ(rep[15] | (rep[16] << 8), jl::crc16(rep + 2, 13));
  jl::ReportDecoder d;
  jl::ReportDecoder::Event e = jl::ReportDecoder::Event::kNone;
  for (const std::uint8_t b : rep) e = d.feed(b);
  ASSERT_EQ(e, jl::ReportDecoder::Event::kFrame);
  EXPECT_EQ(d.sequence(), 0xBEEF);
  const jl::Report got = d.report();
  EXPECT_EQ(got.status, 17);
  EXPECT_EQ(got.frame_status, 9);
  EXPECT_EQ(got.prediction.frame_age, 3);
  EXPECT_EQ(got.prediction.predicted_mask, 0x2);
  EXPECT_EQ(got.prediction.gated_mask, 0x8);
  EXPECT_EQ(got.prediction.periods_bridged, 5);
  EXPECT_EQ(got.compute_ns, 0x01020304u);
}

// The executed twist arrives with its exact bits; the encoder port offers
// it only for the outstanding request's answer and only if every component
// is finite (a joint controller without odometry sends NaN).
TEST(JointLink, TheExecutedTwistIsOfferedOnlyWhenTheAnswerHasOne) {
  const Vec6<float> v = (Vec6<float>() << 0.01f, -0.0f, 1e-40f, -0.2f, 0.7f, 3.0e-3f).finished();
  FakeUart uart;
  platform::LinkJointEncoder<FakeUart> enc(uart);
  enc.start();
  Vec6<float> got = Vec6<float>::Zero();
  EXPECT_FALSE(enc.executed_twist(got));  // no answer yet
  std::uint8_t f[jl::kAnswerBytes];
  jl::encode_answer(0, some_joints(), v, f);
  uart.queue(f, jl::kAnswerBytes);
  enc.poll();
  ASSERT_TRUE(enc.executed_twist(got));
  for (int i = 0; i < 6; ++i) {
    std::uint32_t x = 0, y = 0;
    std::memcpy(&x, &got(i), 4);
    std::memcpy(&y, &v(i), 4);
    EXPECT_EQ(x, y) << i;
  }
  Vec6<double> q;
  ASSERT_TRUE(enc.read(q));
  EXPECT_FALSE(enc.executed_twist(got));  // the next request has no answer yet
  Vec6<float> one_nan = v;
  one_nan(3) = std::numeric_limits<float>::quiet_NaN();
  jl::encode_answer(1, some_joints(), one_nan, f);
  uart.queue(f, jl::kAnswerBytes);
  enc.poll();
  EXPECT_TRUE(enc.answered());
  EXPECT_FALSE(enc.executed_twist(got));
}

// The joints arrive with their exact bits, also values the controller will
// refuse (NaN, infinity): refusing them is observe_joints()'s job.
TEST(JointLink, AnswersCarryTheJointBits) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<Vec6<double>> qs = {some_joints(),
                                        (Vec6<double>() << -0.0, 5e-324, nan, -inf, 1e300, -1.5).finished()};
  jl::AnswerDecoder d;
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    const auto f = answer(static_cast<std::uint16_t>(65535 - i), qs[i]);
    bytes.insert(bytes.end(), f.begin(), f.end());
  }
  const Decoded got = decode(d, bytes);
  ASSERT_EQ(got.seqs.size(), 2u);
  EXPECT_EQ(got.seqs[0], 65535);
  EXPECT_EQ(got.seqs[1], 65534);
  for (std::size_t i = 0; i < qs.size(); ++i) EXPECT_TRUE(same_bits(got.joints[i], qs[i])) << i;
  EXPECT_EQ(d.dropped_bytes(), 0u);
}

// Any one flipped bit of an answer (CRC-16 detects every single-bit error):
// that answer is never delivered, and the good answer behind it is.
TEST(JointLink, EverySingleBitErrorIsRejectedAndTheNextAnswerTaken) {
  const auto bad = answer(1, some_joints()), good = answer(2, 0.5 * some_joints());
  for (int bit = 0; bit < 8 * jl::kAnswerBytes; ++bit) {
    auto bytes = bad;
    bytes[static_cast<std::size_t>(bit / 8)] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    bytes.insert(bytes.end(), good.begin(), good.end());
    jl::AnswerDecoder d;
    const Decoded got = decode(d, bytes);
    ASSERT_EQ(got.seqs.size(), 1u) << bit;
    EXPECT_EQ(got.seqs[0], 2) << bit;
    EXPECT_TRUE(same_bits(got.joints[0], 0.5 * some_joints())) << bit;
    // A flip outside sync and type leaves a frame start: its CRC fails.
    EXPECT_EQ(got.bad_crc, bit >= 24 ? 1 : 0) << bit;
  }
}

// A frame start in line noise swallows the beginning of the real answer;
// when its CRC fails the decoder finds the answer inside what it holds.
TEST(JointLink, DecoderResynchronisesInsideARejectedFrame) {
  std::vector<std::uint8_t> bytes = {0x00, 0xA5, 0x5A, 0x81, 0x07, 0x00};
  const auto f = answer(3, some_joints());
  bytes.insert(bytes.end(), f.begin(), f.end());
  jl::AnswerDecoder d;
  const Decoded got = decode(d, bytes);
  EXPECT_EQ(got.bad_crc, 1);
  ASSERT_EQ(got.seqs.size(), 1u);
  EXPECT_EQ(got.seqs[0], 3);
  EXPECT_EQ(d.dropped_bytes(), 6u);
}

// Request k goes out when the previous period's read happens; read() hands
// over only the answer to it: no answer is a timeout, and an answer that
// comes after its period is stale.
TEST(LinkJointEncoder, ReadsTheAnswerToTheOutstandingRequestOnly) {
  FakeUart uart;
  platform::LinkJointEncoder<FakeUart> enc(uart);
  enc.start();
  std::uint8_t req[jl::kRequestBytes];
  jl::encode_request(0, req);
  ASSERT_EQ(uart.tx, std::vector<std::uint8_t>(req, req + jl::kRequestBytes));
  Vec6<double> q = Vec6<double>::Zero();
  auto a0 = answer(0, some_joints());
  uart.queue(a0.data(), 30);  // half an answer: not yet
  enc.poll();
  EXPECT_FALSE(enc.answered());
  uart.queue(a0.data() + 30, jl::kAnswerBytes - 30);
  ASSERT_TRUE(enc.read(q));
  EXPECT_TRUE(same_bits(q, some_joints()));
  EXPECT_FALSE(enc.read(q));  // request 1 unanswered
  EXPECT_EQ(enc.stats().timeouts, 1u);
  const auto late = answer(1, some_joints()), a2 = answer(2, 2.0 * some_joints());
  uart.queue(late.data(), jl::kAnswerBytes);
  uart.queue(a2.data(), jl::kAnswerBytes);
  ASSERT_TRUE(enc.read(q));
  EXPECT_TRUE(same_bits(q, 2.0 * some_joints()));
  EXPECT_EQ(enc.stats().stale, 1u);
  EXPECT_EQ(enc.stats().answers, 2u);
  EXPECT_EQ(uart.tx.size(), 4u * jl::kRequestBytes);  // requests 0..3
  jl::encode_request(3, req);
  EXPECT_EQ(std::memcmp(uart.tx.data() + 3 * jl::kRequestBytes, req, jl::kRequestBytes), 0);
}

// One poll takes at most kMaxBytesPerPoll bytes, and none after the answer:
// those belong to the next period.
TEST(LinkJointEncoder, PollIsBoundedAndStopsAtTheAnswer) {
  FakeUart uart;
  platform::LinkJointEncoder<FakeUart, 128> enc(uart);
  enc.start();
  uart.rx.assign(1000, 0x55);
  enc.poll();
  EXPECT_EQ(uart.next, 128u);
  uart.rx.clear();
  uart.next = 0;
  const auto a0 = answer(0, some_joints()), a1 = answer(1, some_joints());
  uart.queue(a0.data(), jl::kAnswerBytes);
  uart.queue(a1.data(), jl::kAnswerBytes);
  enc.poll();
  EXPECT_TRUE(enc.answered());
  EXPECT_EQ(uart.next, static_cast<std::size_t>(jl::kAnswerBytes));
}

// The board image's scenario on this target: the stream with its faults,
// read through the port with one read() per period as the control loop
// does, gives the joint-term replay's commands bit for bit (the same hash as
// the constant reading), and the link counts the faults the stream put in.
// The expected counts are worked out here from the plan's residues
// (joint_link_stream.hpp) for periods 0..49, not taken from the writer.
TEST(JointLinkScenario, StreamThroughThePortGivesTheConstantReadingCommands) {
  ASSERT_EQ(kTask113Steps, 50);
  std::uint32_t corrupted = 0, truncated = 0, stale = 0, noisy = 0;
  for (int k = 0; k < 50; ++k) {
    corrupted += k % 7 == 2;                // 2, 9, ..., 44: 7
    truncated += k % 9 == 4 && k % 7 != 2;  // 4, 13, 22, 31, 40, 49: 6
    stale += k % 11 == 3;                   // 3, 14, 25, 36, 47: 5
    noisy += k % 5 == 1;                    // 10
  }
  ASSERT_EQ(corrupted + truncated, 13u);
  // Dropped: the noise (8 bytes), each truncated header (5) and each
  // corrupted copy (79); every byte read is either dropped or in a good
  // frame, so this checks that no byte went unaccounted for. A frame start
  // inside a rejected frame would show in the bad-CRC count instead.
  const std::uint32_t dropped = 8 * noisy + 5 * truncated + 79 * corrupted;
  ASSERT_EQ(dropped, 663u);

  const Vec6<double> q_ref = scenario::joint_term_reading();
  FakeUart uart;
  const scenario::JointLinkFaults faults =
      scenario::write_joint_link_answers(kTask113Steps, q_ref, [&](std::uint8_t b) { uart.rx.push_back(b); });
  EXPECT_EQ(faults.bad_crc, corrupted + truncated);
  EXPECT_EQ(faults.stale, stale);
  platform::LinkJointEncoder<FakeUart> enc(uart);
  enc.start();
  Vec6<double> q = Vec6<double>::Zero();
  auto c = std::make_unique<scenario::EmbeddedController>();
  ASSERT_EQ(scenario::configure_ibvs_case0(*c, kTask113Target, true), Status::kOk);
  const auto r = scenario::replay_reading_joints(
      *c, kTask113, kTask113Steps, [] { return std::uint64_t{0}; },
      [&](int) -> const Vec6<double>* { return enc.read(q) ? &q : nullptr; });
  EXPECT_EQ(r.status, Status::kOk);
  EXPECT_EQ(r.hash, kTask113HashJointTerm);
  EXPECT_EQ(enc.stats().answers, 50u);
  EXPECT_EQ(enc.stats().timeouts, 0u);
  EXPECT_EQ(enc.stats().bad_crc, corrupted + truncated);
  EXPECT_EQ(enc.stats().stale, stale);
  EXPECT_EQ(enc.dropped_bytes(), dropped);
  EXPECT_EQ(uart.next, uart.rx.size());  // every byte read
}

// The sequence number wraps after 65535 requests; answers are still matched.
TEST(LinkJointEncoder, SequenceWrapsAround) {
  FakeUart uart;
  platform::LinkJointEncoder<FakeUart> enc(uart);
  enc.start();
  Vec6<double> q = Vec6<double>::Zero();
  for (std::uint32_t k = 0; k < 65536u + 3u; ++k) {
    const auto f = answer(static_cast<std::uint16_t>(k), some_joints());
    uart.queue(f.data(), jl::kAnswerBytes);
    ASSERT_TRUE(enc.read(q)) << k;
    uart.tx.clear();
  }
  EXPECT_EQ(enc.stats().answers, 65539u);
  EXPECT_EQ(enc.stats().stale, 0u);
}

// The board's loop (firmware/control_loop.hpp) with the link as its joint
// port: a period whose only answer has a bad CRC commands zero with
// kNoJointReading; the periods around it step normally.
TEST(JointLinkScenario, TheControlLoopCommandsZeroInAPeriodWithoutAGoodAnswer) {
  struct ZeroClock {
    std::uint64_t now_ns() const { return 0; }
  };
  using Encoder = platform::LinkJointEncoder<FakeUart>;
  using Loop = ControlLoop<float, scenario::EmbeddedController, ZeroClock, platform::MailboxFeatureSensor<float>,
                           platform::LatchVelocityActuator<float>, Encoder>;
  auto c = std::make_unique<scenario::EmbeddedController>();
  ASSERT_EQ(scenario::configure_ibvs_case0(*c, kTask113Target, true), Status::kOk);
  ZeroClock clock;
  platform::MailboxFeatureSensor<float> sensor;
  platform::LatchVelocityActuator<float> actuator;
  FakeUart uart;
  Encoder enc(uart);
  Loop loop(*c, clock, sensor, actuator, enc);
  enc.start();
  for (int k = 0; k < 3; ++k) {
    auto f = answer(static_cast<std::uint16_t>(k), scenario::joint_term_reading());
    if (k == 1) f[20] ^= 0x10;
    uart.queue(f.data(), jl::kAnswerBytes);
    sensor.post(scenario::frame_of(kTask113[k], static_cast<std::uint32_t>(k + 1)));
    const LoopTick<float> tick = loop.tick();
    EXPECT_EQ(tick.status, k == 1 ? Status::kNoJointReading : Status::kOk) << k;
    EXPECT_EQ(actuator.last().norm() == 0.0f, k == 1) << k;
  }
  EXPECT_EQ(enc.stats().bad_crc, 1u);
  EXPECT_EQ(enc.stats().timeouts, 1u);
}

// A request the byte port refuses is not sent (no half frame on the line),
// is counted, and its period times out; the next one goes out.
TEST(LinkJointEncoder, ARefusedRequestIsNotSentAndItsPeriodTimesOut) {
  FakeUart uart;
  platform::LinkJointEncoder<FakeUart> enc(uart);
  uart.refuse = true;
  enc.start();
  EXPECT_TRUE(uart.tx.empty());
  EXPECT_EQ(enc.stats().requests_dropped, 1u);
  uart.refuse = false;
  Vec6<double> q = Vec6<double>::Zero();
  EXPECT_FALSE(enc.read(q));
  EXPECT_EQ(enc.stats().timeouts, 1u);
  std::uint8_t req[jl::kRequestBytes];
  jl::encode_request(1, req);
  EXPECT_EQ(uart.tx, std::vector<std::uint8_t>(req, req + jl::kRequestBytes));
}

// start() begins again: sequence 0, counts zero, and a frame cut off before
// it does not spoil the first answer after it.
TEST(LinkJointEncoder, StartBeginsAgain) {
  FakeUart uart;
  platform::LinkJointEncoder<FakeUart> enc(uart);
  enc.start();
  Vec6<double> q = Vec6<double>::Zero();
  for (int k = 0; k < 3; ++k) {
    const auto f = answer(static_cast<std::uint16_t>(k), some_joints());
    uart.queue(f.data(), jl::kAnswerBytes);
    ASSERT_TRUE(enc.read(q));
  }
  const auto cut = answer(3, some_joints());
  uart.queue(cut.data(), 30);
  enc.poll();
  uart.tx.clear();
  enc.start();
  std::uint8_t req[jl::kRequestBytes];
  jl::encode_request(0, req);
  EXPECT_EQ(uart.tx, std::vector<std::uint8_t>(req, req + jl::kRequestBytes));
  EXPECT_EQ(enc.stats().answers, 0u);
  const auto a0 = answer(0, 2.0 * some_joints());
  uart.queue(a0.data(), jl::kAnswerBytes);
  ASSERT_TRUE(enc.read(q));
  EXPECT_TRUE(same_bits(q, 2.0 * some_joints()));
  EXPECT_EQ(enc.stats().bad_crc, 0u);  // the cut frame was forgotten, not resynchronised through
  EXPECT_EQ(enc.stats().stale, 0u);
}

// The joint controller's side reads the requests (no payload) in the line.
TEST(JointLink, RequestDecoderFindsTheRequestsAmongOtherBytes) {
  std::vector<std::uint8_t> bytes = {0x00, 0xA5};
  for (const std::uint16_t seq : {std::uint16_t{9}, std::uint16_t{65535}}) {
    std::uint8_t r[jl::kRequestBytes];
    jl::encode_request(seq, r);
    bytes.insert(bytes.end(), r, r + jl::kRequestBytes);
    const auto a = answer(seq, some_joints());
    bytes.insert(bytes.end(), a.begin(), a.end());
  }
  bytes[2 + jl::kRequestBytes + jl::kAnswerBytes + 4] ^= 0x01;  // the second request's sequence
  jl::RequestDecoder d;
  std::vector<std::uint16_t> seqs;
  int bad = 0;
  for (const std::uint8_t b : bytes) {
    const auto e = d.feed(b);
    bad += e == jl::RequestDecoder::Event::kBadCrc;
    if (e == jl::RequestDecoder::Event::kFrame) seqs.push_back(d.sequence());
  }
  EXPECT_EQ(seqs, std::vector<std::uint16_t>{9});
  EXPECT_EQ(bad, 1);
}
