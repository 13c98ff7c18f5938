// A byte port for the joint-link tests: bytes in, bytes out; the receiver
// gives what the test queued, the transmitter keeps what was written.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mppi_vs::test {

struct FakeUart {
  std::vector<std::uint8_t> rx;
  std::size_t next = 0;
  std::vector<std::uint8_t> tx;
  bool read_byte(std::uint8_t& b) {
    if (next >= rx.size()) return false;
    b = rx[next++];
    return true;
  }
  bool refuse = false;  // a full transmit queue
  bool write(const std::uint8_t* p, int n) {
    if (refuse) return false;
    tx.insert(tx.end(), p, p + n);
    return true;
  }
  void queue(const std::uint8_t* p, int n) { rx.insert(rx.end(), p, p + n); }
};

}  // namespace mppi_vs::test
