// Startup of the mps2-an500 (Cortex-M7) image: the vector table. Reset goes
// to picolibc's semihosting crt0 (_start), which enables the FPU, copies
// .data, clears .bss, runs the constructors and calls main; a fault prints
// its name on the semihosting console and exits with status 3, so that a
// crash under QEMU fails the test instead of hanging it.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" {
void _start();
extern std::uint32_t __stack;
}

namespace {
[[noreturn]] void fault(const char* what) {
  std::printf("FAULT: %s\n", what);
  std::exit(3);
}
void nmi_handler() { fault("nmi"); }
void hard_fault_handler() { fault("hard fault"); }
void mem_manage_handler() { fault("memory management fault"); }
void bus_fault_handler() { fault("bus fault"); }
void usage_fault_handler() { fault("usage fault"); }
void unused_handler() { fault("unexpected interrupt"); }

using Handler = void (*)();
}  // namespace

// The UART0 interrupts (IRQ 0 RX, IRQ 1 TX) and UART1's (IRQs 2 and 3): an
// image that enables them defines the handler; otherwise they are unexpected.
extern "C" void mppi_vs_default_irq() { fault("unexpected interrupt"); }
extern "C" void mppi_vs_uart0_irq() __attribute__((weak, alias("mppi_vs_default_irq")));
extern "C" void mppi_vs_uart1_irq() __attribute__((weak, alias("mppi_vs_default_irq")));

// Placed first in flash by picolibc's linker script (.data.init.enter).
// clang-format off
extern "C" __attribute__((section(".data.init.enter"), used)) const Handler __interrupt_vector[16 + 32] = {
    reinterpret_cast<Handler>(&__stack), _start,
    nmi_handler, hard_fault_handler, mem_manage_handler, bus_fault_handler, usage_fault_handler,
    nullptr, nullptr, nullptr, nullptr,
    unused_handler,     // SVCall
    unused_handler,     // debug monitor
    nullptr,
    unused_handler,     // PendSV
    unused_handler,     // SysTick (never enabled as an interrupt)
    mppi_vs_uart0_irq,  // IRQ 0: UART0 RX
    mppi_vs_uart0_irq,  // IRQ 1: UART0 TX
    mppi_vs_uart1_irq,  // IRQ 2: UART1 RX
    mppi_vs_uart1_irq,  // IRQ 3: UART1 TX
    // IRQ 4..31 (the rest of the mps2's lines): unexpected.
    unused_handler, unused_handler, unused_handler, unused_handler,
    unused_handler, unused_handler, unused_handler, unused_handler, unused_handler, unused_handler,
    unused_handler, unused_handler, unused_handler, unused_handler, unused_handler, unused_handler,
    unused_handler, unused_handler, unused_handler, unused_handler, unused_handler, unused_handler,
    unused_handler, unused_handler, unused_handler, unused_handler, unused_handler, unused_handler,
};
// clang-format on
