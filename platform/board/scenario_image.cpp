// The firmware image: runs the MPPI-IBVS CASE #0 control loop on the board
// over the built-in scenario (task #113, frames recorded by the host
// simulator), prints the hash of all commanded velocities, its instruction
// count per control step and its stack high-water mark, and exits with 0 if
// the hash is the host's, 1 if not, 2 if a step failed.
//
// MPPI_VS_IMAGE_PAPER selects the paper's configuration (2000 x 175),
// MPPI_VS_IMAGE_JOINT_TERM the embedded one with the joint-limit term,
// MPPI_VS_IMAGE_DEFAULT the board's configuration (64 x 56 with the
// default profile and the joint-limit term; it then also replays the
// scenario through the control loop under faults, fault_replay.hpp), MPPI_VS_IMAGE_K100 the same at
// the paper's K = 100, T = 175, MPPI_VS_IMAGE_SWEEP the scheme sweep (every other MPPI model, one
// after the other, scheme_sweep.hpp: exit 0 if every hash is the host's, else 1); otherwise the embedded one.
#include <cinttypes>
#include <cstdio>
#include <iterator>
#include <type_traits>

#include "mppi_vs/platform/board/systick_clock.hpp"
#include "mppi_vs/scenario/configs.hpp"
#include "mppi_vs/scenario/fault_replay.hpp"
#include "mppi_vs/scenario/scheme_sweep.hpp"
#include "mppi_vs/scenario/task113.inc"

extern "C" std::uint32_t __heap_end;  // bottom of the stack region (picolibc's linker script)

namespace {
using namespace mppi_vs;

#if defined(MPPI_VS_IMAGE_SWEEP)
// One controller per model type, below.
#elif defined(MPPI_VS_IMAGE_PAPER)
using Controller = scenario::PaperController;
constexpr int kSteps = kTask113PaperSteps;
constexpr std::uint64_t kExpectedHash = kTask113HashPaper;
constexpr const char* kConfig = "paper 2000x175";
constexpr bool kJointTerm = false;
#elif defined(MPPI_VS_IMAGE_K100)
using Controller = scenario::K100Controller;
constexpr int kSteps = kTask113Steps;
constexpr std::uint64_t kExpectedHash = kTask113HashK100;
constexpr const char* kConfig = "board at the paper's Test 10 size: 100x175, default profile, joint-limit term";
constexpr bool kJointTerm = true;
#elif defined(MPPI_VS_IMAGE_DEFAULT)
using Controller = scenario::BoardController;
constexpr int kSteps = kTask113Steps;
constexpr std::uint64_t kExpectedHash = kTask113HashDefault;
constexpr const char* kConfig = "board: 64x56, default profile, joint-limit term";
constexpr bool kJointTerm = true;
#elif defined(MPPI_VS_IMAGE_JOINT_TERM)
using Controller = scenario::EmbeddedController;
constexpr int kSteps = kTask113Steps;
constexpr std::uint64_t kExpectedHash = kTask113HashJointTerm;
constexpr const char* kConfig = "embedded with the joint-limit term";
constexpr bool kJointTerm = true;
#else
using Controller = scenario::EmbeddedController;
constexpr int kSteps = kTask113Steps;
constexpr std::uint64_t kExpectedHash = kTask113HashEmbedded;
constexpr const char* kConfig = "embedded";
constexpr bool kJointTerm = false;
#endif

constexpr std::uint32_t kPaint = 0xC0FFEE11u;
#if !defined(MPPI_VS_IMAGE_SWEEP)
Controller g_controller;  // static storage: the whole workspace is known at link time
#endif

// Fills the unused stack with a pattern, to measure the high-water mark.
__attribute__((noinline)) void paint_stack() {
  std::uint32_t* p = &__heap_end;
  volatile std::uint32_t here = 0;
  auto* top = reinterpret_cast<std::uint32_t*>(reinterpret_cast<std::uintptr_t>(&here) - 256);
  while (p < top) *p++ = kPaint;
}
std::uint32_t stack_high_water(std::uint32_t stack_top) {
  const std::uint32_t* p = &__heap_end;
  while (*p == kPaint) ++p;
  return stack_top - static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(p));
}

}  // namespace

extern "C" std::uint32_t __stack;

#if defined(MPPI_VS_IMAGE_SWEEP)
namespace {
template <class Model>
scenario::SweepController<Model> g_sweep;  // static storage, one controller per model type
static_assert(std::size(kTask113HashSweep) == scenario::kSweepSchemes, "regenerate task113.inc");

unsigned sweep_sizeof(scenario::SweepScheme s) {
  return scenario::with_sweep_model(s, kTask113Target, [](const auto& m, const mppi::MppiParams&) {
    return static_cast<unsigned>(sizeof(g_sweep<std::decay_t<decltype(m)>>));
  });
}
}  // namespace

int main() {
  paint_stack();
  platform::SysTickClock clock;
  clock.start();
  const double tpi = platform::ticks_per_instruction(clock);
  const double instr_per_tick = tpi > 0.0 ? 1.0 / tpi : 0.0;
  int failed = 0;
  for (int i = 0; i < scenario::kSweepSchemes; ++i) {
    const auto s = static_cast<scenario::SweepScheme>(i);
    const scenario::ReplayResult r =
        scenario::with_sweep_model(s, kTask113Target, [&](const auto& m, const mppi::MppiParams& p) {
          using Model = std::decay_t<decltype(m)>;
          return scenario::replay_sweep_model(g_sweep<Model>, m, p, kTask113, kTask113Steps,
                                              [&] { return clock.now_ticks(); });
        });
    const bool match = r.status == Status::kOk && r.hash == kTask113HashSweep[i];
    failed += !match;
    std::printf("scheme=%s steps=%d status=%s instructions_per_step mean=%.0f max=%.0f sizeof_controller=%u\n",
                scenario::sweep_name(s), r.steps, to_string(r.status),
                static_cast<double>(r.total_ticks) / r.steps * instr_per_tick,
                static_cast<double>(r.max_step_ticks) * instr_per_tick, sweep_sizeof(s));
    std::printf("hash %s=%016" PRIx64 " expected=%016" PRIx64 " %s\n", scenario::sweep_name(s), r.hash,
                kTask113HashSweep[i], match ? "MATCH" : "MISMATCH");
  }
  std::printf("stack_high_water=%" PRIu32 "\n",
              stack_high_water(static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack))));
  return failed == 0 ? 0 : 1;
}
#else
int main() {
  paint_stack();
  platform::SysTickClock clock;
  clock.start();
  const double tpi = platform::ticks_per_instruction(clock);
#if defined(MPPI_VS_IMAGE_DEFAULT) || defined(MPPI_VS_IMAGE_K100)
  const Status configured = scenario::configure_ibvs_default(g_controller, kTask113Target);
#else
  const Status configured = scenario::configure_ibvs_case0(g_controller, kTask113Target, kJointTerm);
#endif
  if (configured != Status::kOk) {
    std::printf("configure failed\n");
    return 2;
  }
  const afma6::Joints<double> q = scenario::joint_term_reading();
  const scenario::ReplayResult r = scenario::replay(
      g_controller, kTask113, kSteps, [&] { return clock.now_ticks(); }, kJointTerm ? &q : nullptr);
  const double instr_per_tick = tpi > 0.0 ? 1.0 / tpi : 0.0;
  std::printf("config=%s steps=%d status=%s\n", kConfig, r.steps, to_string(r.status));
  std::printf("hash=%016" PRIx64 " expected=%016" PRIx64 " %s\n", r.hash, kExpectedHash,
              r.hash == kExpectedHash ? "MATCH" : "MISMATCH");
  std::printf("instructions_per_step mean=%.0f max=%.0f (ticks per instruction %.5f)\n",
              static_cast<double>(r.total_ticks) / r.steps * instr_per_tick,
              static_cast<double>(r.max_step_ticks) * instr_per_tick, tpi);
  bool faults_match = true;
#if defined(MPPI_VS_IMAGE_DEFAULT)
  // The same configuration through the control loop under a real camera's faults (fault_replay.hpp).
  if (scenario::configure_ibvs_default(g_controller, kTask113Target) != Status::kOk) return 2;
  const scenario::ReplayResult f = scenario::replay_with_faults(g_controller, kTask113, kSteps, &q);
  faults_match = f.status == Status::kOk && f.hash == kTask113HashDefaultFaults;
  std::printf("hash default_faults=%016" PRIx64 " expected=%016" PRIx64 " %s\n", f.hash, kTask113HashDefaultFaults,
              faults_match ? "MATCH" : "MISMATCH");
#endif
  std::printf("sizeof_controller=%u stack_high_water=%" PRIu32 "\n", static_cast<unsigned>(sizeof(Controller)),
              stack_high_water(static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack))));
  if (r.status != Status::kOk) return 2;
  return r.hash == kExpectedHash && faults_match ? 0 : 1;
}
#endif
