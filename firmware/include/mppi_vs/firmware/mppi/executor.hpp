// How the MPPI core spreads its sample blocks over workers. An executor
// runs f(index, worker) for every index in [0, n), each worker on a fixed,
// contiguous share; the core keeps one accumulator per worker and merges
// them exactly, so the result does not depend on the number of workers.
// The board uses SerialExecutor; the host thread pool is in platform/host.
#pragma once

namespace mppi_vs::mppi {

struct SerialExecutor {
  int workers() const { return 1; }
  template <class F>
  void run(int n, F&& f) {
    for (int i = 0; i < n; ++i) f(i, 0);
  }
};

}  // namespace mppi_vs::mppi
