// The board image, the product: the board configuration's control loop
// (MPPI-IBVS CASE #0, 64 x 56, default profile, joint-limit term; the
// controller of mppi_vs_image_default) closing the loop through its own
// ports. The features come over UART1 (feature_link.hpp: the target once,
// then a frame per camera frame), the joints and the executed twist over
// UART0 (joint_link.hpp), where each command goes out followed by a report
// of the loop's status and compute time. Both UARTs move their bytes in
// their interrupt handlers (IrqCmsdkUart). No recorded scenario inside.
//
// A period starts when the answer to its joint request is in (bounded: a
// period whose answer does not come in time runs without one, kNoJointReading
// and the safe command), as a lockstep simulator drives it: the host sends
// the period's features frame, then the joint answer, and waits for the
// command and report (sim_host: mppi_vs_sim --board). On a board a 20 ms
// timer would start the period instead.
//
// The loop's clock: period k starts at k x 20 ms, and within it the SysTick
// counts, converted at one instruction per cycle at 600 MHz (under QEMU with
// -icount shift=0 a tick is 40 instructions): the timing model's time,
// without the divide and square-root stalls (toolchain/README.md).
//
//   qemu-system-arm -M mps2-an500 -serial JOINT_LINK -serial FEATURE_LINK
//     -semihosting-config enable=on,target=native -icount shift=0,align=off,sleep=off -kernel IMAGE
#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "mppi_vs/firmware/control_loop.hpp"
#include "mppi_vs/platform/board/cmsdk_uart.hpp"
#include "mppi_vs/platform/board/systick_clock.hpp"
#include "mppi_vs/platform/link_feature_sensor.hpp"
#include "mppi_vs/platform/link_joint_encoder.hpp"
#include "mppi_vs/platform/link_velocity_actuator.hpp"
#include "mppi_vs/scenario/configs.hpp"

namespace {
using namespace mppi_vs;

constexpr std::uint64_t kPeriodNs = 20'000'000;
// The step's compute budget [ns on the loop's clock]: 80 % of the period.
// A build with a smaller one shows the deadline fallback on the board.
#ifndef MPPI_VS_BOARD_BUDGET_NS
#define MPPI_VS_BOARD_BUDGET_NS 16000000
#endif
constexpr std::uint64_t kBudgetNs = MPPI_VS_BOARD_BUDGET_NS;

// Each ring holds two periods of its line (IrqCmsdkUart).
using Uart = platform::IrqCmsdkUart<512>;
using Encoder = platform::LinkJointEncoder<Uart>;
using Actuator = platform::OdometryLinkActuator<Uart, Encoder>;
using Sensor = platform::LinkFeatureSensor<Uart>;

Uart g_joint_uart(platform::Mmio{platform::cmsdk::kUart0}, platform::cmsdk::kUart0RxIrq, platform::cmsdk::kUart0TxIrq);
Uart g_feature_uart(platform::Mmio{platform::cmsdk::kUart1}, platform::cmsdk::kUart1RxIrq,
                    platform::cmsdk::kUart1TxIrq);
scenario::BoardController g_controller;  // static storage
Encoder g_encoder(g_joint_uart);
Actuator g_actuator(g_joint_uart, g_encoder);
Sensor g_sensor(g_feature_uart, CameraIntrinsics<float>::paper());

// The loop's clock (above): ns = period start + ticks x ns_per_tick_x3 / 3.
struct PeriodClock {
  platform::SysTickClock* systick = nullptr;
  std::uint64_t ns_per_tick_x3 = 0;  // 3 x [ns] per tick, exact for 40 instructions a tick at 600 MHz
  std::uint64_t period_start_ns = 0, tick_at_start = 0;
  void start_period(std::uint64_t ns) {
    period_start_ns = ns;
    tick_at_start = systick->now_ticks();
  }
  std::uint64_t now_ns() const { return period_start_ns + (systick->now_ticks() - tick_at_start) * ns_per_tick_x3 / 3; }
};

// How long to wait, in polls of an empty ring (a few tens of instructions
// each): the bytes come from QEMU's I/O thread in host time. The target
// waits for QEMU and the host to connect (seconds of a slow host); a period
// for the host to step its world (well under a second), so that a lost
// answer costs one bounded wait, not a hang.
constexpr std::uint32_t kMaxPollsForTarget = 1u << 28, kMaxPollsPerPeriod = 1u << 24;

// Polls until done() or max_polls, keeping the SysTick's 24-bit extension current.
template <class Done>
bool wait_for(platform::SysTickClock& systick, std::uint32_t max_polls, Done&& done) {
  for (std::uint32_t i = 0; i < max_polls; ++i) {
    if (done()) return true;
    if ((i & 0xFFFu) == 0) systick.now_ticks();
  }
  return done();
}
}  // namespace

// Called once at the end of every period: the mark at which the timing
// model's exec-log count (sim_host/scripts/board-cycles.sh) splits the
// board's work into periods. Outside the step, so not in its compute time.
extern "C" __attribute__((noinline)) void mppi_vs_period_end() { __asm__ volatile(""); }

extern "C" void mppi_vs_uart0_irq() { g_joint_uart.service(); }
extern "C" void mppi_vs_uart1_irq() { g_feature_uart.service(); }

int main() {
  platform::SysTickClock systick;
  systick.start();
  const double tpi = platform::ticks_per_instruction(systick);
  const auto instructions_per_tick = static_cast<std::uint64_t>(std::lround(tpi > 0.0 ? 1.0 / tpi : 0.0));
  g_joint_uart.enable(115200);
  g_feature_uart.enable(115200);

  VisualTarget<float> target{};
  mppi::MppiParams params;  // the default profile
  if (!wait_for(systick, kMaxPollsForTarget, [&] { return g_sensor.read_target(target, params.seed); })) {
    std::printf("board: no target on the feature link\n");
    return 2;
  }
  const Status configured = scenario::configure_ibvs_case0(g_controller, target, true, params);
  std::printf(
      "board: MPPI-IBVS CASE #0 K=%d T=%d, default profile, joint-limit term; configure=%s; "
      "%" PRIu64 " instructions per SysTick tick; budget %" PRIu64 " ns\n",
      scenario::kBoardSamples, scenario::kBoardHorizon, to_string(configured), instructions_per_tick, kBudgetNs);
  if (configured != Status::kOk) return 2;

  PeriodClock clock{&systick, instructions_per_tick * 5u};  // [ns] per instruction at 600 MHz: 5/3
  LoopConfig config;
  config.budget_ns = kBudgetNs;
  ControlLoop<float, scenario::BoardController, PeriodClock, Sensor, Actuator, Encoder> loop(
      g_controller, clock, g_sensor, g_actuator, g_encoder, config);
  g_encoder.start();
  g_actuator.start();
  for (std::uint64_t k = 0;; ++k) {
    wait_for(systick, kMaxPollsPerPeriod, [] {
      g_encoder.poll();
      return g_encoder.answered();
    });
    clock.start_period(k * kPeriodNs);
    const LoopTick<float> tick = loop.tick();
    g_actuator.report(tick.status, tick.frame_status, tick.prediction, tick.compute_ns);
    mppi_vs_period_end();
  }
}
