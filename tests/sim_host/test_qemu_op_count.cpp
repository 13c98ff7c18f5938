// The QEMU exec-log counter against logs written out by hand in QEMU 7.2's
// format (the lines are those of a real -d in_asm,exec,nochain log of the M7
// image, with the blocks shortened), so every count below is countable by eye.
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "mppi_vs/qemu_op_count.hpp"

using mppi_vs::sim::count_ops_by_segment;
using mppi_vs::sim::OpCounts;

namespace {

const char* const kBlockA =  // 3 instructions, one single-precision divide
    "----------------\n"
    "IN: _ZN7mppi_vs4mppi8MppiCoreE\n"
    "0x00001000:  ee80 0a20  vdiv.f32 s0, s0, s1\n"
    "0x00001004:  ee20 0a01  vmul.f32 s0, s0, s2\n"
    "0x00001008:  e7fa       b        #0x1000\n"
    "\n";
const char* const kBlockB =  // 2 instructions, a double square root
    "----------------\n"
    "IN: _ZN7mppi_vs4mppi8MppiCoreE\n"
    "0x00002000:  eeb1 0bc0  vsqrt.f64 d0, d0\n"
    "0x00002004:  fb90 f0f1  sdiv     r0, r0, r1\n"
    "\n";
const char* const kPrintf =  // 1 instruction
    "----------------\n"
    "IN: printf\n"
    "0x00003000:  b40f       push     {r0, r1, r2, r3}\n"
    "\n";

std::string trace(const char* host, const char* pc, const char* sym) {
  return std::string("Trace 0: ") + host + " [00800408/" + pc + "/00000110/ff020200] " + sym + "\n";
}

std::vector<OpCounts> count(const std::string& log) {
  std::istringstream in(log);
  return count_ops_by_segment(in, "printf");
}

}  // namespace

TEST(QemuOpCount, MultipliesEachBlockByItsExecutionsAndSplitsAtPrintf) {
  const std::string a = trace("0x7f0000000100", "00001000", "_ZN7mppi_vs4mppi8MppiCoreE");
  const std::string b = trace("0x7f0000000200", "00002000", "_ZN7mppi_vs4mppi8MppiCoreE");
  const std::string p = trace("0x7f0000000300", "00003000", "printf");
  const std::string log = std::string(kBlockA) + a + a + "cpu_io_recompile: rewound execution of TB to 00001004\n" + a +
                          kBlockB + b + kPrintf + p + p + a;
  const auto s = count(log);
  ASSERT_EQ(s.size(), 2u);
  // Before printf: A three times (9 instructions, 3 divides), B once (2, one sqrt.f64, one sdiv).
  EXPECT_EQ(s[0].instructions, 11u);
  EXPECT_EQ(s[0].fdiv32, 3u);
  EXPECT_EQ(s[0].fsqrt32, 0u);
  EXPECT_EQ(s[0].fsqrt64, 1u);
  EXPECT_EQ(s[0].idiv, 1u);
  // From printf on: its two blocks are one entry (2 instructions), then A once.
  EXPECT_EQ(s[1].instructions, 5u);
  EXPECT_EQ(s[1].fdiv32, 1u);
  EXPECT_EQ(s[1].fsqrt64, 0u);
}

TEST(QemuOpCount, AReusedHostAddressTakesTheNewListing) {
  // QEMU flushed its code cache and put block B where A was.
  const std::string at = trace("0x7f0000000100", "00001000", "f");
  const std::string log = std::string(kBlockA) + at + at + kBlockB + at + at + at;
  const auto s = count(log);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].instructions, 2u * 3u + 3u * 2u);
  EXPECT_EQ(s[0].fdiv32, 2u);
  EXPECT_EQ(s[0].fsqrt64, 3u);
}

TEST(QemuOpCount, ABlockWithoutAListingIsNotCounted) {
  // Logging started after the translation: nothing is known of the block.
  const auto s = count(trace("0x7f0000000900", "00009000", "f") + kBlockA + trace("0x7f0000000100", "00001000", "f"));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].instructions, 3u);
}

TEST(QemuOpCount, CyclesAddTheDivideAndSquareRootLatencies) {
  OpCounts c;
  c.instructions = 1000;
  c.fdiv32 = 2;
  c.fsqrt32 = 1;
  c.fdiv64 = 1;
  c.idiv = 1;
  // 1000 + 3 x (16 - 1) + 1 x (30 - 1) + 1 x (12 - 1)
  EXPECT_DOUBLE_EQ(mppi_vs::sim::m7_cycles(c), 1000.0 + 45.0 + 29.0 + 11.0);
}

TEST(QemuOpCount, TheProfileCountsEachAddressOverAllItsListings) {
  // A runs twice, then QEMU reuses A's host address for B, which runs three
  // times, and A is translated again elsewhere and runs once: per address,
  // A's instructions 3 times, B's 3 times; the segments are unchanged.
  const std::string a1 = trace("0x7f0000000100", "00001000", "f");
  const std::string a2 = trace("0x7f0000000500", "00001000", "f");
  const std::string log = std::string(kBlockA) + a1 + a1 + kBlockB + a1 + a1 + a1 + kBlockA + a2;
  std::map<std::uint32_t, OpCounts> by_address;
  std::istringstream in(log);
  const auto s = count_ops_by_segment(in, "printf", &by_address);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].instructions, 3u * 3u + 3u * 2u);
  ASSERT_EQ(by_address.size(), 5u);
  for (const std::uint32_t pc : {0x1000u, 0x1004u, 0x1008u, 0x2000u, 0x2004u})
    EXPECT_EQ(by_address[pc].instructions, 3u) << std::hex << pc;
  EXPECT_EQ(by_address[0x1000u].fdiv32, 3u);
  EXPECT_EQ(by_address[0x1004u].fdiv32, 0u);
  EXPECT_EQ(by_address[0x2000u].fsqrt64, 3u);
  EXPECT_EQ(by_address[0x2004u].idiv, 3u);
  std::uint64_t total = 0;
  for (const auto& [pc, c] : by_address) total += c.instructions;
  EXPECT_EQ(total, s[0].instructions);
}
