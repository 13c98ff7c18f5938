// A compute deadline handed to a control step: the step polls expired()
// between units of work and, once it is true, stops and returns its fallback.
// Type-erased through a function pointer so that it crosses the host's
// virtual controller interface and costs one indirect call on the board.
#pragma once

#include <cstdint>

namespace mppi_vs {

struct Deadline {
  bool (*poll)(const void* context) = nullptr;  ///< true once the budget is spent
  const void* context = nullptr;

  bool expired() const { return poll != nullptr && poll(context); }
  /// No deadline: expired() is always false.
  static Deadline none() { return {}; }
};

/// A deadline at an absolute time of a clock (any type with now_ns()).
template <class Clock>
struct ClockDeadline {
  Clock* clock = nullptr;
  std::uint64_t at_ns = 0;  ///< expired from this time on [ns]

  static bool poll(const void* self) {
    const auto* d = static_cast<const ClockDeadline*>(self);
    return d->clock->now_ns() >= d->at_ns;
  }
  Deadline deadline() const { return Deadline{&ClockDeadline::poll, this}; }
};

}  // namespace mppi_vs
