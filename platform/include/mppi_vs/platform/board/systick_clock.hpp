// Board clock port: the Cortex-M SysTick, a 24-bit down counter on the core
// clock, extended to 64 bits in software (call now_ticks() at least once
// per 2^24 ticks). Under QEMU with -icount shift=0 the mps2 core clock ticks
// once per 40 instructions, which is how the image counts its instructions.
#pragma once

#include <cstdint>

namespace mppi_vs::platform {

class SysTickClock {
 public:
  void start() {
    reg(kLoad) = kMask;
    reg(kVal) = 0;
    reg(kCtrl) = 0x5u;  // processor clock, enabled, no interrupt
    last_ = kMask;
    high_ = 0;
  }
  /// Ticks since start().
  std::uint64_t now_ticks() {
    const std::uint32_t v = reg(kVal) & kMask;
    if (v > last_) high_ += kMask + 1u;  // wrapped
    last_ = v;
    return high_ + (kMask - v);
  }

 private:
  static constexpr std::uintptr_t kCtrl = 0xE000E010u, kLoad = 0xE000E014u, kVal = 0xE000E018u;
  static constexpr std::uint32_t kMask = 0x00FFFFFFu;
  static volatile std::uint32_t& reg(std::uintptr_t a) { return *reinterpret_cast<volatile std::uint32_t*>(a); }
  std::uint32_t last_ = kMask;
  std::uint64_t high_ = 0;
};

/// SysTick ticks per instruction, from a loop of known length (2
/// instructions an iteration): 1/40 under QEMU -icount shift=0.
inline double ticks_per_instruction(SysTickClock& clock) {
  constexpr std::uint32_t kIter = 1u << 20;
  const std::uint64_t t0 = clock.now_ticks();
  std::uint32_t n = kIter;
  __asm__ volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(n) : : "cc");
  return static_cast<double>(clock.now_ticks() - t0) / (2.0 * kIter);
}

}  // namespace mppi_vs::platform
