// The board's interrupt-driven UART (board/cmsdk_uart.hpp) on the host,
// against a model of the CMSDK APB UART written from its documentation (ARM
// DDI 0479; QEMU 7.2's hw/char/cmsdk-apb-uart.c behaves the same): one byte
// each way, reading DATA empties the receiver, a second byte before that
// sets RX overrun, the transmitter stays busy until the byte is on the line
// (complete_tx() here, which is what real hardware does and QEMU does not),
// interrupt status set by an event and cleared through INTCLEAR.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "mppi_vs/platform/board/cmsdk_uart.hpp"

using namespace mppi_vs::platform;
namespace c = mppi_vs::platform::cmsdk;

namespace {
struct UartModel {
  std::uint32_t state = 0, ctrl = 0, intstatus = 0, bauddiv = 0;
  std::uint8_t rxbuf = 0, txbuf = 0;
  std::vector<std::uint8_t> line;  // bytes transmitted

  void receive(std::uint8_t b) {
    if (state & c::kRxFull) {
      state |= c::kRxOverrun;
    } else {
      rxbuf = b;
      state |= c::kRxFull;
    }
    if (ctrl & c::kRxIntEnable) intstatus |= c::kIntRx;
  }
  void complete_tx() {
    if (!(state & c::kTxFull)) return;
    line.push_back(txbuf);
    state &= ~c::kTxFull;
    if (ctrl & c::kTxIntEnable) intstatus |= c::kIntTx;
  }
};

struct ModelRegs {
  UartModel* m;
  std::uint32_t read(std::uintptr_t offset) const {
    switch (offset) {
      case c::kData: m->state &= ~c::kRxFull; return m->rxbuf;
      case c::kState: return m->state;
      case c::kCtrl: return m->ctrl;
      case c::kBaudDiv: return m->bauddiv;
      default: return 0;
    }
  }
  void write(std::uintptr_t offset, std::uint32_t v) const {
    switch (offset) {
      case c::kData:
        if (m->state & c::kTxFull) {
          m->state |= c::kTxOverrun;
        } else {
          m->txbuf = static_cast<std::uint8_t>(v);
          m->state |= c::kTxFull;
        }
        break;
      case c::kState: m->state &= ~(v & (c::kTxOverrun | c::kRxOverrun)); break;
      case c::kCtrl: m->ctrl = v; break;
      case c::kIntClear: m->intstatus &= ~v; break;
      case c::kBaudDiv: m->bauddiv = v; break;
      default: break;
    }
  }
};

struct ModelNvic {
  static inline std::uint32_t enabled = 0, pending = 0;
  static inline std::uint8_t priority[32] = {};
  static void enable(std::uint32_t irq) { enabled |= 1u << irq; }
  static void pend(std::uint32_t irq) { pending |= 1u << irq; }
  static void set_priority(std::uint32_t irq, std::uint8_t p) { priority[irq] = p; }
  static void reset() {
    enabled = pending = 0;
    for (auto& p : priority) p = 0xFF;
  }
};

using Uart = IrqCmsdkUart<16, 8, ModelRegs, ModelNvic>;

// Runs the handler as the NVIC would, while a line is raised or pended; the
// handler must leave both low within a few entries (else it would livelock).
void run_interrupts(UartModel& m, Uart& u) {
  int entries = 0;
  for (; entries < 10 && (m.intstatus != 0 || ModelNvic::pending != 0); ++entries) {
    ModelNvic::pending = 0;
    u.service();
  }
  EXPECT_LT(entries, 10) << "the interrupt never settles";
}
}  // namespace

TEST(IrqCmsdkUart, EnableSetsTheBaudBothInterruptsAndOnePriority) {
  ModelNvic::reset();
  UartModel m;
  m.receive(0x42);  // a byte left from before
  Uart u(ModelRegs{&m}, c::kUart0RxIrq, c::kUart0TxIrq);
  u.enable(115200);
  EXPECT_EQ(m.bauddiv, 25000000u / 115200u);  // 217
  EXPECT_EQ(m.ctrl, c::kTxEnable | c::kRxEnable | c::kTxIntEnable | c::kRxIntEnable);
  EXPECT_EQ(ModelNvic::enabled, 0x3u);
  EXPECT_EQ(ModelNvic::priority[0], ModelNvic::priority[1]);
  EXPECT_NE(ModelNvic::priority[0], 0xFF);
  std::uint8_t b = 0;
  EXPECT_FALSE(u.read_byte(b));  // the old byte was dropped
  EXPECT_EQ(m.state & c::kRxFull, 0u);
}

TEST(IrqCmsdkUart, ReceivedBytesReachTheRingInOrderAndOverrunsCount) {
  ModelNvic::reset();
  UartModel m;
  Uart u(ModelRegs{&m}, 0, 1);
  u.enable(115200);
  for (std::uint8_t k = 0; k < 10; ++k) {
    m.receive(k);
    run_interrupts(m, u);
  }
  for (std::uint8_t k = 0; k < 10; ++k) {
    std::uint8_t b = 0xFF;
    ASSERT_TRUE(u.read_byte(b));
    EXPECT_EQ(b, k);
  }
  EXPECT_EQ(u.rx_lost(), 0u);
  m.receive(1);
  m.receive(2);  // before the handler ran: the UART overruns
  run_interrupts(m, u);
  EXPECT_EQ(u.rx_lost(), 1u);
  for (std::uint8_t k = 0; k < 20; ++k) {  // 15 fit in the ring, then it refuses
    m.receive(k);
    run_interrupts(m, u);
  }
  EXPECT_EQ(u.rx_lost(), 1u + 6u);  // 1 overrun + (1 + 20 - 15) ring overflows
}

// A request leaves one byte per transmit-done interrupt, also when the
// handler runs while the transmitter is still busy (a pend, or RX traffic).
TEST(IrqCmsdkUart, WritesGoOutInOrderThroughABusyTransmitter) {
  ModelNvic::reset();
  UartModel m;
  Uart u(ModelRegs{&m}, 0, 1);
  u.enable(115200);
  const std::uint8_t req[] = {0xA5, 0x5A, 0x01, 0x07, 0x00, 0x12, 0x34};
  ASSERT_TRUE(u.write(req, 7));
  EXPECT_EQ(ModelNvic::pending, 1u << 1);
  run_interrupts(m, u);
  EXPECT_EQ(m.state & c::kTxFull, c::kTxFull);  // the first byte is in the transmitter
  EXPECT_FALSE(u.tx_drained());
  for (int i = 0; i < 20 && (m.state & c::kTxFull); ++i) {
    EXPECT_FALSE(u.tx_drained()) << i;
    m.receive(static_cast<std::uint8_t>(i));  // RX traffic enters the handler while TX is busy
    run_interrupts(m, u);
    m.complete_tx();
    run_interrupts(m, u);
  }
  EXPECT_TRUE(u.tx_drained());
  EXPECT_EQ(m.line, std::vector<std::uint8_t>(req, req + 7));
  EXPECT_EQ(m.state & c::kTxOverrun, 0u);  // never written while full
}

TEST(IrqCmsdkUart, AWriteThatDoesNotFitIsRefusedWhole) {
  ModelNvic::reset();
  UartModel m;
  Uart u(ModelRegs{&m}, 0, 1);
  u.enable(115200);
  const std::uint8_t bytes[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_FALSE(u.write(bytes, 8));  // the TX ring holds 7
  ASSERT_TRUE(u.write(bytes, 5));
  EXPECT_FALSE(u.write(bytes, 3));  // 2 free
  run_interrupts(m, u);             // byte 1 moves into the transmitter: 3 free
  ASSERT_TRUE(u.write(bytes + 5, 3));
  for (int i = 0; i < 20 && (m.state & c::kTxFull); ++i) {
    m.complete_tx();
    run_interrupts(m, u);
  }
  EXPECT_EQ(m.line, (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 7, 8}));
}
