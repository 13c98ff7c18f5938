// Board UART: the ARM CMSDK APB UART of the MPS2 boards (QEMU's mps2-an500
// has five; UART0 is QEMU's first -serial, its RX interrupt is IRQ 0 and its
// TX interrupt IRQ 1; UART1 the second, IRQs 2 and 3). The UART holds one byte each way: at 115200 baud a
// byte comes every 87 us, far more often than a 20 ms control period reads.
// So the byte port the link uses (read_byte / write) is IrqCmsdkUart, which
// moves the bytes between the UART and two rings in its interrupt handler;
// CmsdkUart is the register layer under it. Registers and the interrupt
// controller are policies (Mmio, Nvic on the board), so that the handler
// runs on the host against a model of the UART (test_cmsdk_uart.cpp).
#pragma once

#include <atomic>
#include <cstdint>

#include "mppi_vs/platform/byte_ring.hpp"

namespace mppi_vs::platform {

/// The device register of type T at address a.
template <class T>
volatile T& device_register(std::uintptr_t a) {
  return *reinterpret_cast<volatile T*>(a);  // NOLINT(performance-no-int-to-ptr): a fixed device address
}

/// Memory-mapped registers at base.
struct Mmio {
  std::uintptr_t base;
  std::uint32_t read(std::uintptr_t offset) const { return device_register<std::uint32_t>(base + offset); }
  void write(std::uintptr_t offset, std::uint32_t v) const { device_register<std::uint32_t>(base + offset) = v; }
};

/// The Cortex-M NVIC, external interrupts 0..31.
struct Nvic {
  static void enable(std::uint32_t irq) { device_register<std::uint32_t>(0xE000E100u) = 1u << irq; }  // ISER0
  static void pend(std::uint32_t irq) { device_register<std::uint32_t>(0xE000E200u) = 1u << irq; }    // ISPR0
  /// IPR: a byte per interrupt.
  static void set_priority(std::uint32_t irq, std::uint8_t p) { device_register<std::uint8_t>(0xE000E400u + irq) = p; }
};

namespace cmsdk {
inline constexpr std::uintptr_t kUart0 = 0x40004000u, kUart1 = 0x40005000u;
inline constexpr std::uint32_t kUart0RxIrq = 0, kUart0TxIrq = 1, kUart1RxIrq = 2, kUart1TxIrq = 3;
inline constexpr std::uint32_t kPeripheralClockHz = 25000000u;  ///< mps2 APB clock
// Register offsets and bits (ARM CMSDK APB UART, DDI 0479).
inline constexpr std::uintptr_t kData = 0x00u, kState = 0x04u, kCtrl = 0x08u, kIntClear = 0x0Cu, kBaudDiv = 0x10u;
inline constexpr std::uint32_t kTxFull = 1u << 0, kRxFull = 1u << 1, kTxOverrun = 1u << 2, kRxOverrun = 1u << 3;
inline constexpr std::uint32_t kTxEnable = 1u << 0, kRxEnable = 1u << 1, kTxIntEnable = 1u << 2, kRxIntEnable = 1u << 3;
inline constexpr std::uint32_t kIntTx = 1u << 0, kIntRx = 1u << 1;
}  // namespace cmsdk

template <class Regs = Mmio>
class CmsdkUart {
 public:
  explicit CmsdkUart(Regs regs) : regs_(regs) {}

  /// Enables receiver and transmitter at the given baud rate [bit/s]
  /// (bauddiv = clock / baud, 16 to 2^20 - 1), with or without their
  /// interrupts; drops a byte left in the receiver.
  void enable(std::uint32_t baud, bool interrupts) {
    using namespace cmsdk;
    std::uint32_t div = baud > 0 ? kPeripheralClockHz / baud : 0;
    div = div < 16 ? 16 : (div > 0xFFFFFu ? 0xFFFFFu : div);
    regs_.write(kCtrl, 0);
    regs_.write(kBaudDiv, div);
    if (rx_full()) (void)rx();
    regs_.write(kState, kRxOverrun | kTxOverrun);  // write 1 to clear
    regs_.write(kIntClear, kIntRx | kIntTx);
    regs_.write(kCtrl, kTxEnable | kRxEnable | (interrupts ? kTxIntEnable | kRxIntEnable : 0u));
  }
  bool rx_full() const { return (regs_.read(cmsdk::kState) & cmsdk::kRxFull) != 0; }
  std::uint8_t rx() { return static_cast<std::uint8_t>(regs_.read(cmsdk::kData) & 0xFFu); }
  bool tx_full() const { return (regs_.read(cmsdk::kState) & cmsdk::kTxFull) != 0; }
  void tx(std::uint8_t b) { regs_.write(cmsdk::kData, b); }
  void clear_interrupts() { regs_.write(cmsdk::kIntClear, cmsdk::kIntRx | cmsdk::kIntTx); }
  /// Whether the receiver lost a byte since the last call (then cleared).
  bool take_rx_overrun() {
    if (!(regs_.read(cmsdk::kState) & cmsdk::kRxOverrun)) return false;
    regs_.write(cmsdk::kState, cmsdk::kRxOverrun);
    return true;
  }

 private:
  Regs regs_;
};

/// The UART with its bytes moved by interrupts: service() is the handler of
/// both the RX and the TX interrupt (enable() gives them one priority, so it
/// never interrupts itself); read_byte() and write() are the control loop's
/// side and never wait. kRxBytes - 1 must hold what arrives between two
/// reads: on a board two periods of the line (230 bytes each at 115200 baud
/// and 20 ms, since poll() leaves the bytes after an answer for the next
/// period), so 512. kTxBytes - 1 must hold what one period sends: the
/// joint link's request, command and report, 50 bytes (joint_link.hpp).
template <std::uint32_t kRxBytes, std::uint32_t kTxBytes = 64, class Regs = Mmio, class Irq = Nvic>
class IrqCmsdkUart {
 public:
  IrqCmsdkUart(Regs regs, std::uint32_t rx_irq, std::uint32_t tx_irq) : uart_(regs), rx_irq_(rx_irq), tx_irq_(tx_irq) {}

  /// Enables the UART, its interrupts and their NVIC lines.
  void enable(std::uint32_t baud) {
    uart_.enable(baud, true);
    Irq::set_priority(rx_irq_, kPriority);
    Irq::set_priority(tx_irq_, kPriority);
    Irq::enable(rx_irq_);
    Irq::enable(tx_irq_);
  }
  /// The interrupt handler: takes the received byte into the RX ring, and
  /// hands the transmitter the next byte of the TX ring if it is free. The
  /// interrupts are cleared first, so an event after the checks below
  /// raises them again (QEMU raises TX at once when a byte written here has
  /// gone). Bounded: at most 4 bytes in, 1 out.
  void service() {
    uart_.clear_interrupts();
    for (int i = 0; i < 4 && uart_.rx_full(); ++i) rx_.push(uart_.rx());
    if (uart_.take_rx_overrun())
      overruns_.store(overruns_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    std::uint8_t b = 0;
    if (!uart_.tx_full() && tx_.pop(b)) uart_.tx(b);
  }
  bool read_byte(std::uint8_t& b) { return rx_.pop(b); }
  /// Queues all n bytes, or none if they do not fit, and pends the TX
  /// interrupt, which sends them as the transmitter frees.
  bool write(const std::uint8_t* p, int n) {
    if (n < 0 || static_cast<std::uint32_t>(n) > tx_.space()) return false;
    for (int i = 0; i < n; ++i) tx_.push(p[i]);
    std::atomic_signal_fence(std::memory_order_seq_cst);  // the ring's stores before the pend
    Irq::pend(tx_irq_);
    return true;
  }
  /// True once every queued byte has gone to the UART and its holding
  /// register is free again; the last byte may still be shifting out (87 us
  /// at 115200 baud). Before a stop, so that the last frame is not cut off.
  bool tx_drained() const { return tx_.space() == tx_.capacity() && !uart_.tx_full(); }
  /// Bytes lost since start: the RX ring was full, or the UART overran
  /// before service() came (then at least one byte each time).
  std::uint32_t rx_lost() const { return rx_.overflows() + overruns_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::uint8_t kPriority = 0x80;
  CmsdkUart<Regs> uart_;
  std::uint32_t rx_irq_, tx_irq_;
  ByteRing<kRxBytes> rx_;
  ByteRing<kTxBytes> tx_;
  std::atomic<std::uint32_t> overruns_{0};  // written by service() only
};

}  // namespace mppi_vs::platform
