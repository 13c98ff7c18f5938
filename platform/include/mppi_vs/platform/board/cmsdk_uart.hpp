// Board UART: the ARM CMSDK APB UART of the MPS2 boards (QEMU's mps2-an500
// has five; UART0 is QEMU's first -serial). Polled, one byte of buffer each
// way: read_byte() must be called at least once per byte time (87 us at
// 115200 baud), else the receiver overruns (counted by take_rx_overrun()).
// A board with DMA or a FIFO would give the same two calls over its ring.
#pragma once

#include <cstdint>

namespace mppi_vs::platform {

class CmsdkUart {
 public:
  static constexpr std::uintptr_t kUart0 = 0x40004000u;
  static constexpr std::uint32_t kPeripheralClockHz = 25000000u;  ///< mps2 APB clock

  explicit CmsdkUart(std::uintptr_t base) : base_(base) {}

  /// Enables receiver and transmitter at the given baud rate [bit/s]
  /// (bauddiv = clock / baud, which the UART requires to be >= 16).
  void enable(std::uint32_t baud) {
    std::uint32_t div = baud > 0 ? kPeripheralClockHz / baud : 0;
    if (div < 16) div = 16;
    reg(kCtrl) = 0;
    reg(kBaudDiv) = div;
    reg(kState) = kRxOverrun | kTxOverrun;  // write 1 to clear
    reg(kCtrl) = kTxEnable | kRxEnable;
  }
  /// The received byte, if one is waiting.
  bool read_byte(std::uint8_t& b) {
    if (!(reg(kState) & kRxFull)) return false;
    b = static_cast<std::uint8_t>(reg(kData) & 0xFFu);
    return true;
  }
  /// Sends b, waiting at most kTxPolls polls (a byte time at 600 MHz and
  /// 115200 baud is about 52 k cycles) for the transmit buffer.
  bool write_byte(std::uint8_t b) {
    for (std::uint32_t i = 0; i < kTxPolls; ++i) {
      if (!(reg(kState) & kTxFull)) {
        reg(kData) = b;
        return true;
      }
    }
    return false;
  }
  /// Whether a received byte was lost since the last call (then cleared).
  bool take_rx_overrun() {
    if (!(reg(kState) & kRxOverrun)) return false;
    reg(kState) = kRxOverrun;
    return true;
  }

 private:
  static constexpr std::uintptr_t kData = 0x00u, kState = 0x04u, kCtrl = 0x08u, kBaudDiv = 0x10u;
  static constexpr std::uint32_t kTxFull = 1u << 0, kRxFull = 1u << 1, kTxOverrun = 1u << 2, kRxOverrun = 1u << 3;
  static constexpr std::uint32_t kTxEnable = 1u << 0, kRxEnable = 1u << 1;
  static constexpr std::uint32_t kTxPolls = 1u << 17;
  volatile std::uint32_t& reg(std::uintptr_t offset) const {
    return *reinterpret_cast<volatile std::uint32_t*>(base_ + offset);
  }
  std::uintptr_t base_;
};

}  // namespace mppi_vs::platform
