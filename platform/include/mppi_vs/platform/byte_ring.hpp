// A single-producer single-consumer byte ring between an interrupt handler
// and the control loop (one core): the producer only writes head_, the
// consumer only tail_, each published with release and read with acquire,
// so neither side needs to mask interrupts. Capacity N - 1 bytes, N a power
// of two; a byte that does not fit is counted, not stored.
#pragma once

#include <atomic>
#include <cstdint>

namespace mppi_vs::platform {

template <std::uint32_t N>
class ByteRing {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "N must be a power of two");
  static_assert(std::atomic<std::uint32_t>::is_always_lock_free, "an interrupt handler cannot take a lock");

 public:
  /// Producer side. False (and counted) if the ring is full.
  bool push(std::uint8_t b) {
    const std::uint32_t h = head_.load(std::memory_order_relaxed);
    const std::uint32_t next = (h + 1) & (N - 1);
    if (next == tail_.load(std::memory_order_acquire)) {
      overflows_.store(overflows_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
      return false;
    }
    buf_[h] = b;
    head_.store(next, std::memory_order_release);
    return true;
  }
  /// Consumer side. False if the ring is empty.
  bool pop(std::uint8_t& b) {
    const std::uint32_t t = tail_.load(std::memory_order_relaxed);
    if (t == head_.load(std::memory_order_acquire)) return false;
    b = buf_[t];
    tail_.store((t + 1) & (N - 1), std::memory_order_release);
    return true;
  }
  /// Producer side: bytes that push() will take now (only grows meanwhile).
  std::uint32_t space() const {
    const std::uint32_t used =
        (head_.load(std::memory_order_relaxed) - tail_.load(std::memory_order_acquire)) & (N - 1);
    return N - 1 - used;
  }
  /// Bytes the producer could not store (ever; written by the producer only).
  std::uint32_t overflows() const { return overflows_.load(std::memory_order_relaxed); }
  static constexpr std::uint32_t capacity() { return N - 1; }

 private:
  std::uint8_t buf_[N] = {};
  std::atomic<std::uint32_t> head_{0}, tail_{0}, overflows_{0};
};

}  // namespace mppi_vs::platform
