// The interrupt-to-loop byte ring (byte_ring.hpp): FIFO order across many
// wrap-arounds, capacity N - 1, and a full ring that counts what it refuses
// without overwriting what it holds.
#include <gtest/gtest.h>

#include <cstdint>

#include "mppi_vs/platform/byte_ring.hpp"

using mppi_vs::platform::ByteRing;

TEST(ByteRing, KeepsOrderAcrossWrapArounds) {
  ByteRing<16> ring;
  std::uint8_t in = 0, out = 0;
  for (int round = 0; round < 100; ++round) {
    const int n = 1 + round % 15;  // 1 to 15 bytes at a time: the indices wrap many times, mid-batch
    for (int i = 0; i < n; ++i) ASSERT_TRUE(ring.push(in++));
    for (int i = 0; i < n; ++i) {
      std::uint8_t b = 0;
      ASSERT_TRUE(ring.pop(b));
      ASSERT_EQ(b, out++);
    }
    std::uint8_t b = 0;
    ASSERT_FALSE(ring.pop(b));
  }
  EXPECT_EQ(ring.overflows(), 0u);
}

TEST(ByteRing, AFullRingRefusesAndCounts) {
  ByteRing<8> ring;
  static_assert(ByteRing<8>::capacity() == 7);
  for (std::uint8_t i = 0; i < 7; ++i) ASSERT_TRUE(ring.push(i));
  EXPECT_FALSE(ring.push(100));
  EXPECT_FALSE(ring.push(101));
  EXPECT_EQ(ring.overflows(), 2u);
  for (std::uint8_t i = 0; i < 7; ++i) {
    std::uint8_t b = 0;
    ASSERT_TRUE(ring.pop(b));
    EXPECT_EQ(b, i);  // the refused bytes overwrote nothing
  }
  EXPECT_TRUE(ring.push(9));  // room again
}
