// How the MPPI core spreads its sample blocks over workers. An executor
// runs f(index, worker) for every index in [0, n), each worker on a fixed,
// contiguous share; the core keeps one accumulator per worker and merges
// them exactly, so the result does not depend on the number of workers.
// The board uses SerialExecutor; the host thread pool is in platform/host.
#pragma once

#include "mppi_vs/firmware/deadline.hpp"

namespace mppi_vs::mppi {

struct SerialExecutor {
  int workers() const { return 1; }
  template <class F>
  void run(int n, F&& f) {
    for (int i = 0; i < n; ++i) f(i, 0);
  }
};

/// Runs fn(block, worker) for the n blocks unless the deadline expires first
/// (polled before each block); false if any block was skipped. Each worker
/// writes only its own flag in skipped, so there is no data race.
template <int W, class Executor, class Fn>
bool run_until_deadline(Executor& executor, int n, const Deadline& deadline, bool (&skipped)[W], const Fn& fn) {
  for (bool& f : skipped) f = false;
  executor.run(n, [&](int b, int w) {
    if (skipped[w] || deadline.expired()) {
      skipped[w] = true;
      return;
    }
    fn(b, w);
  });
  for (bool f : skipped)
    if (f) return false;
  return true;
}

}  // namespace mppi_vs::mppi
