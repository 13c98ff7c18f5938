// The joint link's cost per period on the board's side: decoding one answer
// (79 bytes, CRC-16 at its end), one period of the encoder port (poll the
// answer, send the next request) and sending one command (31 bytes) over a
// UART that costs nothing.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "mppi_vs/platform/link_joint_encoder.hpp"
#include "mppi_vs/platform/link_velocity_actuator.hpp"

namespace {
using namespace mppi_vs;
namespace jl = platform::joint_link;

Vec6<double> joints() { return (Vec6<double>() << 0.31, -0.12, 0.05, 1.2, -0.4, 2.9).finished(); }

void BM_JointLinkDecodeAnswer(benchmark::State& state) {
  std::uint8_t f[jl::kAnswerBytes];
  jl::encode_answer(5, joints(), jl::no_odometry(), f);
  jl::AnswerDecoder d;
  for (auto _ : state) {
    int answers = 0;
    for (const std::uint8_t b : f) answers += d.feed(b) == jl::AnswerDecoder::Event::kFrame;
    benchmark::DoNotOptimize(answers);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * jl::kAnswerBytes);
}
BENCHMARK(BM_JointLinkDecodeAnswer);

// Each period the UART holds the answer to the outstanding request: all
// 65536 answers are encoded before the timing starts.
struct ReplayUart {
  std::vector<std::uint8_t> answers;
  std::size_t next = 0, end = 0;
  ReplayUart() : answers(65536u * jl::kAnswerBytes) {
    for (unsigned k = 0; k < 65536u; ++k) {
      std::uint8_t f[jl::kAnswerBytes];
      jl::encode_answer(static_cast<std::uint16_t>(k), joints(), jl::no_odometry(), f);
      std::copy(f, f + jl::kAnswerBytes, answers.begin() + static_cast<std::ptrdiff_t>(k) * jl::kAnswerBytes);
    }
  }
  bool read_byte(std::uint8_t& b) {
    if (next >= end) return false;
    b = answers[next++];
    return true;
  }
  bool write(const std::uint8_t* /*p*/, int /*n*/) {
    // The request for answer k: serve it.
    if (next >= answers.size()) next = 0;
    end = next + jl::kAnswerBytes;
    return true;
  }
};

void BM_LinkJointEncoderPeriod(benchmark::State& state) {
  ReplayUart uart;
  platform::LinkJointEncoder<ReplayUart> enc(uart);
  enc.start();
  Vec6<double> q;
  for (auto _ : state) benchmark::DoNotOptimize(enc.read(q));
  if (enc.stats().timeouts != 0) state.SkipWithError("an answer was missed");
}
BENCHMARK(BM_LinkJointEncoderPeriod);

// The byte port takes the frame and keeps nothing (a ring push on the board).
struct SinkUart {
  std::uint32_t bytes = 0;
  bool write(const std::uint8_t* p, int n) {
    bytes += static_cast<std::uint32_t>(n) + p[n - 1];  // read the last byte: the frame was built
    return true;
  }
};

void BM_LinkVelocityActuatorSend(benchmark::State& state) {
  SinkUart uart;
  platform::LinkVelocityActuator<SinkUart> act(uart);
  act.start();
  const Vec6<float> v = (Vec6<float>() << 0.05f, -0.02f, 0.11f, 0.3f, -0.07f, 0.0f).finished();
  for (auto _ : state) {
    act.send(v);
    benchmark::DoNotOptimize(uart.bytes);
  }
  if (act.stats().sent != state.iterations()) state.SkipWithError("a command was not sent");
}
BENCHMARK(BM_LinkVelocityActuatorSend);
}  // namespace
