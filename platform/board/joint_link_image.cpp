// The joint-link image: the embedded controller with the joint-limit term
// (as mppi_vs_image_joint_term), talking to the joint controller over UART0
// (joint_link.hpp), its bytes moved by the UART's interrupts
// (IrqCmsdkUart). Each period's read() takes the answer to the last request
// and sends the next, with the line faults of scenario/joint_link_stream.hpp
// in the stream; after the step the period's command goes out in a command
// frame (LinkVelocityActuator). A period whose answer is not in the ring yet
// waits for it (bounded; QEMU delivers in host time), which only the first
// one needs. Every answer carries the joint-term image's constant reading,
// so the commands must hash to that image's value, here and on the host
// that decodes them from the line.
//
// Run with the stream on the UART (board.joint_link_over_uart):
//   qemu-system-arm -M mps2-an500 ... -serial stdio -kernel IMAGE < STREAM > OUT
// Prints the link counts against the stream's and the hash; exits 0 if both
// match, 1 if not, 2 if a period failed. OUT holds the requests and commands.
#include <cinttypes>
#include <cstdio>

#include "mppi_vs/platform/board/cmsdk_uart.hpp"
#include "mppi_vs/platform/board/systick_clock.hpp"
#include "mppi_vs/platform/link_joint_encoder.hpp"
#include "mppi_vs/platform/link_velocity_actuator.hpp"
#include "mppi_vs/scenario/configs.hpp"
#include "mppi_vs/scenario/joint_link_stream.hpp"
#include "mppi_vs/scenario/task113.inc"

namespace {
using namespace mppi_vs;

// The RX ring holds the whole stream: QEMU hands the UART the stream's next
// byte as soon as the interrupt handler has taken the last one, so all of
// it (5,008 bytes) arrives during the first periods, not one answer after
// each request as from a real joint controller. A board needs two periods'
// worth, 512 bytes (IrqCmsdkUart). MPPI_VS_JOINT_LINK_RX_RING overrides it,
// to see the image fail with a ring too small for the stream.
#ifndef MPPI_VS_JOINT_LINK_RX_RING
#define MPPI_VS_JOINT_LINK_RX_RING 8192
#endif
constexpr std::uint32_t kRxRingBytes = MPPI_VS_JOINT_LINK_RX_RING;
using Uart = platform::IrqCmsdkUart<kRxRingBytes>;

scenario::EmbeddedController g_controller;  // static storage, as the other images
Uart g_uart(platform::Mmio{platform::cmsdk::kUart0}, platform::cmsdk::kUart0RxIrq, platform::cmsdk::kUart0TxIrq);
platform::LinkJointEncoder<Uart> g_encoder(g_uart);
platform::LinkVelocityActuator<Uart> g_actuator(g_uart);

// How long a period waits for its answer, in polls of an empty ring (about
// 20 instructions each). The bytes come from QEMU's I/O thread in host time:
// the first period waits for the link to come up, up to several seconds of a
// slow host; later ones find their answer in the ring (the whole stream has
// arrived by then) and wait at most a fraction of a second, so that a broken
// link fails the test in seconds, not at QEMU's timeout.
constexpr std::uint32_t kMaxPollsFirstPeriod = 1u << 28, kMaxPollsPerPeriod = 1u << 22;

// Counts the stream puts in, from the same plan the host wrote it with.
scenario::JointLinkFaults expected_faults() {
  return scenario::write_joint_link_answers(kTask113Steps, scenario::joint_term_reading(), [](std::uint8_t) {});
}
}  // namespace

extern "C" void mppi_vs_uart0_irq() { g_uart.service(); }

int main() {
  platform::SysTickClock clock;
  clock.start();
  g_uart.enable(115200);
  if (scenario::configure_ibvs_case0(g_controller, kTask113Target, true) != Status::kOk) {
    std::printf("configure failed\n");
    return 2;
  }
  g_encoder.start();
  g_actuator.start();
  Vec6<double> q = Vec6<double>::Zero();
  int waited = 0;  // periods whose answer was not in the ring when the period began
  const scenario::ReplayResult r = scenario::replay_reading_joints(
      g_controller, kTask113, kTask113Steps, [&] { return clock.now_ticks(); },
      [&](int k) -> const Vec6<double>* {
        g_encoder.poll();
        waited += !g_encoder.answered();
        const std::uint32_t max_polls = k == 0 ? kMaxPollsFirstPeriod : kMaxPollsPerPeriod;
        for (std::uint32_t i = 0; i < max_polls && !g_encoder.answered(); ++i) {
          g_encoder.poll();
          if ((i & 0xFFFu) == 0) clock.now_ticks();  // keep the 24-bit SysTick extension current
        }
        return g_encoder.read(q) ? &q : nullptr;
      },
      [](int, const Vec6<float>& v) { g_actuator.send(v); });
  // The last command must leave before the image stops: a board's line takes
  // 2.7 ms for it; QEMU's takes nothing, so here this returns at once.
  for (std::uint32_t i = 0; i < kMaxPollsPerPeriod && !g_uart.tx_drained(); ++i) {
  }
  const platform::JointLinkStats& s = g_encoder.stats();
  const scenario::JointLinkFaults want = expected_faults();
  const platform::CommandLinkStats& cmd = g_actuator.stats();
  const std::uint32_t lost = g_uart.rx_lost();
  const auto n = static_cast<std::uint32_t>(kTask113Steps);
  const bool link_ok = s.answers == n && s.timeouts == 0 && s.bad_crc == want.bad_crc && s.stale == want.stale &&
                       s.requests_dropped == 0 && lost == 0 && cmd.sent == n && cmd.dropped == 0 && cmd.non_finite == 0;
  std::printf("config=embedded with the joint-limit term, joints over UART0 (interrupts) steps=%d status=%s\n", r.steps,
              to_string(r.status));
  std::printf("link answers=%" PRIu32 " timeouts=%" PRIu32 " bad_crc=%" PRIu32 " (stream %" PRIu32 ") stale=%" PRIu32
              " (stream %" PRIu32 ") dropped_bytes=%" PRIu32 " requests_dropped=%" PRIu32 " rx_lost=%" PRIu32 " %s\n",
              s.answers, s.timeouts, s.bad_crc, want.bad_crc, s.stale, want.stale, g_encoder.dropped_bytes(),
              s.requests_dropped, lost, link_ok ? "LINK_OK" : "LINK_MISMATCH");
  std::printf("commands sent=%" PRIu32 " dropped=%" PRIu32 " non_finite=%" PRIu32 "\n", cmd.sent, cmd.dropped,
              cmd.non_finite);
  std::printf("periods that waited for their answer=%d (the first waits for the link to come up)\n", waited);
  std::printf("hash=%016" PRIx64 " expected=%016" PRIx64 " %s\n", r.hash, kTask113HashJointTerm,
              r.hash == kTask113HashJointTerm ? "MATCH" : "MISMATCH");
  if (r.status != Status::kOk) return 2;
  return link_ok && r.hash == kTask113HashJointTerm ? 0 : 1;
}
