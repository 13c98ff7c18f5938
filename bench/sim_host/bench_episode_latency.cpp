// Latency distribution of the control step over a whole episode: MPPI-IBVS
// CASE #0 at the paper's configuration (K = 2000, T = 175) on task #113, 90 s
// of simulated time (4500 control steps). Reports the median, p99 and max of
// the controller's compute time per step [ms] against the 20 ms period.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "mppi_vs/sim/episode.hpp"

using namespace mppi_vs;

namespace {
void BM_EpisodeStepLatency(benchmark::State& state) {
  sim::TaskSpec t;
  t.scheme = sim::Scheme::kMppiIbvs;
  t.oMc_init = pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15);
  t.oMc_desired = paper_desired_pose_1<double>();
  t.duration_s = static_cast<double>(state.range(1));
  t.mppi.threads = static_cast<int>(state.range(0));
  std::vector<double> ms;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop idiom
    std::vector<sim::TrajectorySample> traj;
    traj.reserve(5000);
    std::string err;
    if (!sim::run_episode(t, &traj, &err)) state.SkipWithError(err.c_str());
    for (const auto& s : traj) ms.push_back(s.compute_ms);
  }
  if (ms.empty()) return;
  std::sort(ms.begin(), ms.end());
  auto at = [&](double q) { return ms[static_cast<std::size_t>(q * static_cast<double>(ms.size() - 1))]; };
  state.counters["steps"] = static_cast<double>(ms.size());
  state.counters["p50_ms"] = at(0.5);
  state.counters["p99_ms"] = at(0.99);
  state.counters["max_ms"] = ms.back();
  state.counters["over_20ms_pct"] = 100.0 *
                                    static_cast<double>(ms.end() - std::upper_bound(ms.begin(), ms.end(), 20.0)) /
                                    static_cast<double>(ms.size());
}
}  // namespace

BENCHMARK(BM_EpisodeStepLatency)
    ->ArgNames({"threads", "sim_s"})
    ->Args({1, 90})
    ->Args({2, 90})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
