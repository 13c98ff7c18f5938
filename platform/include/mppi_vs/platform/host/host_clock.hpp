// Host clock port: std::chrono::steady_clock.
#pragma once

#include <chrono>
#include <cstdint>

namespace mppi_vs::platform {

struct HostClock {
  std::uint64_t now_ns() const {
    return static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
            .count());
  }
};

}  // namespace mppi_vs::platform
