// The joint-link image: the embedded controller with the joint-limit term
// (as mppi_vs_image_joint_term), but each period's joint reading comes over
// UART0 from the joint controller (joint_link.hpp): a request goes out, the
// answer comes in, with the line faults of scenario/joint_link_stream.hpp in
// the stream. Every answer carries the joint-term image's constant reading,
// so the commands must hash to that image's value.
//
// Run with the stream on the UART (board.joint_link_over_uart):
//   qemu-system-arm -M mps2-an500 ... -serial stdio -kernel IMAGE < STREAM
// Prints the link counts against the stream's and the hash; exits 0 if both
// match, 1 if not, 2 if a period failed.
#include <cinttypes>
#include <cstdio>

#include "mppi_vs/platform/board/cmsdk_uart.hpp"
#include "mppi_vs/platform/board/systick_clock.hpp"
#include "mppi_vs/platform/link_joint_encoder.hpp"
#include "mppi_vs/platform/scenario/configs.hpp"
#include "mppi_vs/platform/scenario/joint_link_stream.hpp"
#include "mppi_vs/platform/scenario/task113.inc"

namespace {
using namespace mppi_vs;

scenario::EmbeddedController g_controller;  // static storage, as the other images
platform::CmsdkUart g_uart(platform::CmsdkUart::kUart0);
platform::LinkJointEncoder<platform::CmsdkUart> g_encoder(g_uart);

// How long a period waits for its answer, in polls (about 15 instructions
// each). QEMU hands the UART the next byte of its input once the guest has
// read the last one, from its own thread: the 50 periods wait about 1.5 M
// instructions in all. The bound, 125 M instructions, is about 2 s of a
// slow host per missing answer.
constexpr std::uint32_t kMaxPollsPerPeriod = 1u << 23;

// Counts the stream puts in, from the same plan the host wrote it with.
scenario::JointLinkFaults expected_faults() {
  return scenario::write_joint_link_answers(kTask113Steps, scenario::joint_term_reading(), [](std::uint8_t) {});
}
}  // namespace

int main() {
  platform::SysTickClock clock;
  clock.start();
  g_uart.enable(115200);
  if (scenario::configure_ibvs_case0(g_controller, kTask113Target, true) != Status::kOk) {
    std::printf("configure failed\n");
    return 2;
  }
  g_encoder.start();
  Vec6<double> q = Vec6<double>::Zero();
  std::uint64_t wait_ticks = 0;
  const scenario::ReplayResult r = scenario::replay_reading_joints(
      g_controller, kTask113, kTask113Steps, [&] { return clock.now_ticks(); },
      [&](int) -> const Vec6<double>* {
        const std::uint64_t t0 = clock.now_ticks();
        for (std::uint32_t i = 0; i < kMaxPollsPerPeriod && !g_encoder.answered(); ++i) {
          g_encoder.poll();
          if ((i & 0xFFFu) == 0) clock.now_ticks();  // keep the 24-bit SysTick extension current
        }
        wait_ticks += clock.now_ticks() - t0;
        return g_encoder.read(q) ? &q : nullptr;
      });
  const platform::JointLinkStats& s = g_encoder.stats();
  const scenario::JointLinkFaults want = expected_faults();
  const bool overrun = g_uart.take_rx_overrun();
  const bool link_ok = s.answers == static_cast<std::uint32_t>(kTask113Steps) && s.timeouts == 0 &&
                       s.bad_crc == want.bad_crc && s.stale == want.stale && s.tx_dropped == 0 && !overrun;
  std::printf("config=embedded with the joint-limit term, joints over UART0 steps=%d status=%s\n", r.steps,
              to_string(r.status));
  std::printf("link answers=%" PRIu32 " timeouts=%" PRIu32 " bad_crc=%" PRIu32 " (stream %" PRIu32 ") stale=%" PRIu32
              " (stream %" PRIu32 ") dropped_bytes=%" PRIu32 " tx_dropped=%" PRIu32 " rx_overrun=%d %s\n",
              s.answers, s.timeouts, s.bad_crc, want.bad_crc, s.stale, want.stale, g_encoder.dropped_bytes(),
              s.tx_dropped, overrun ? 1 : 0, link_ok ? "LINK_OK" : "LINK_MISMATCH");
  std::printf("hash=%016" PRIx64 " expected=%016" PRIx64 " %s\n", r.hash, kTask113HashJointTerm,
              r.hash == kTask113HashJointTerm ? "MATCH" : "MISMATCH");
  std::printf("ticks waiting for answers=%" PRIu64 " in the controller=%" PRIu64 "\n", wait_ticks, r.total_ticks);
  if (r.status != Status::kOk) return 2;
  return link_ok && r.hash == kTask113HashJointTerm ? 0 : 1;
}
