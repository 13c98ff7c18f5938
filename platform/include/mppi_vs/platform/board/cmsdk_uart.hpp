// Board UART: the ARM CMSDK APB UART of the MPS2 boards (QEMU's mps2-an500
// has five; UART0 is QEMU's first -serial, its RX interrupt is IRQ 0 and its
// TX interrupt IRQ 1). The UART holds one byte each way: at 115200 baud a
// byte comes every 87 us, far more often than a 20 ms control period reads.
// So the byte port the link uses (read_byte / write_byte) is IrqCmsdkUart,
// which moves the bytes between the UART and two rings in its interrupt
// handler; CmsdkUart is the register layer under it.
#pragma once

#include <cstdint>

#include "mppi_vs/platform/byte_ring.hpp"

namespace mppi_vs::platform {

class CmsdkUart {
 public:
  static constexpr std::uintptr_t kUart0 = 0x40004000u;
  static constexpr std::uint32_t kUart0RxIrq = 0, kUart0TxIrq = 1;
  static constexpr std::uint32_t kPeripheralClockHz = 25000000u;  ///< mps2 APB clock

  explicit CmsdkUart(std::uintptr_t base) : base_(base) {}

  /// Enables receiver and transmitter at the given baud rate [bit/s]
  /// (bauddiv = clock / baud, 16 to 2^20 - 1), with or without their
  /// interrupts; drops a byte left in the receiver.
  void enable(std::uint32_t baud, bool interrupts) {
    std::uint32_t div = baud > 0 ? kPeripheralClockHz / baud : 0;
    div = div < 16 ? 16 : (div > 0xFFFFFu ? 0xFFFFFu : div);
    reg(kCtrl) = 0;
    reg(kBaudDiv) = div;
    const std::uint32_t stale_byte = reg(kData);
    (void)stale_byte;
    reg(kState) = kRxOverrun | kTxOverrun;  // write 1 to clear
    reg(kIntClear) = kIntRx | kIntTx;
    reg(kCtrl) = kTxEnable | kRxEnable | (interrupts ? kTxIntEnable | kRxIntEnable : 0u);
  }
  bool rx_full() const { return (reg(kState) & kRxFull) != 0; }
  std::uint8_t rx() { return static_cast<std::uint8_t>(reg(kData) & 0xFFu); }
  bool tx_full() const { return (reg(kState) & kTxFull) != 0; }
  void tx(std::uint8_t b) { reg(kData) = b; }
  void clear_interrupts() { reg(kIntClear) = kIntRx | kIntTx; }
  /// Whether a received byte was lost in the UART since the last call (then cleared).
  bool take_rx_overrun() {
    if (!(reg(kState) & kRxOverrun)) return false;
    reg(kState) = kRxOverrun;
    return true;
  }

 private:
  static constexpr std::uintptr_t kData = 0x00u, kState = 0x04u, kCtrl = 0x08u, kIntClear = 0x0Cu, kBaudDiv = 0x10u;
  static constexpr std::uint32_t kTxFull = 1u << 0, kRxFull = 1u << 1, kTxOverrun = 1u << 2, kRxOverrun = 1u << 3;
  static constexpr std::uint32_t kTxEnable = 1u << 0, kRxEnable = 1u << 1, kTxIntEnable = 1u << 2,
                                 kRxIntEnable = 1u << 3;
  static constexpr std::uint32_t kIntTx = 1u << 0, kIntRx = 1u << 1;
  volatile std::uint32_t& reg(std::uintptr_t offset) const {
    return *reinterpret_cast<volatile std::uint32_t*>(base_ + offset);
  }
  std::uintptr_t base_;
};

/// The UART with its bytes moved by interrupts: service() is the handler of
/// both the RX and the TX interrupt; read_byte() and write_byte() are the
/// control loop's side and never wait. kRxBytes must hold what arrives
/// between two reads (one period of the line: 230 bytes at 115200 baud and
/// 20 ms); kTxBytes one period's requests.
template <std::uint32_t kRxBytes, std::uint32_t kTxBytes = 64>
class IrqCmsdkUart {
 public:
  IrqCmsdkUart(std::uintptr_t base, std::uint32_t tx_irq) : uart_(base), tx_irq_(tx_irq) {}

  /// Enables the UART and its interrupts, and the RX and TX lines in the NVIC.
  void enable(std::uint32_t baud, std::uint32_t rx_irq) {
    uart_.enable(baud, true);
    nvic(kIser) = (1u << rx_irq) | (1u << tx_irq_);
  }
  /// The interrupt handler: takes every received byte into the RX ring, and
  /// hands the transmitter the next byte of the TX ring if it is free. The
  /// interrupt is cleared first: QEMU raises it again at once when a byte
  /// written here has gone.
  void service() {
    uart_.clear_interrupts();
    for (int i = 0; i < 4 && uart_.rx_full(); ++i) rx_.push(uart_.rx());  // one byte, unless a late entry
    std::uint8_t b = 0;
    if (!uart_.tx_full() && tx_.pop(b)) uart_.tx(b);
  }
  bool read_byte(std::uint8_t& b) { return rx_.pop(b); }
  /// Queues b and pends the TX interrupt, which sends it when the
  /// transmitter is free; false if the TX ring is full.
  bool write_byte(std::uint8_t b) {
    if (!tx_.push(b)) return false;
    nvic(kIspr) = 1u << tx_irq_;
    return true;
  }
  /// Bytes lost: the RX ring was full, or the UART overran before service().
  std::uint32_t rx_lost() { return rx_.overflows() + (uart_.take_rx_overrun() ? 1u : 0u); }

 private:
  static constexpr std::uintptr_t kIser = 0xE000E100u, kIspr = 0xE000E200u;  // NVIC set-enable, set-pending
  static volatile std::uint32_t& nvic(std::uintptr_t a) { return *reinterpret_cast<volatile std::uint32_t*>(a); }
  CmsdkUart uart_;
  std::uint32_t tx_irq_;
  ByteRing<kRxBytes> rx_;
  ByteRing<kTxBytes> tx_;
};

}  // namespace mppi_vs::platform
