// MPPI throughput. One control step (both passes) per iteration; items =
// sample-steps (K x T), so items_per_second is the sample-steps per second
// of the community's throughput figure.
//   - every scheme at the paper's configuration, 1 and 2 threads;
//   - MPPI-IBVS CASE #0 over K in {100, 500, 1000, 2000, 4000} x T in {50, 175, 250};
//   - MPPI-IBVS under the paper's profile (the numpy peer's step);
//   - the Gaussian generator alone;
//   - the straightforward reference MPPI of the tests (double, dynamic Eigen,
//     stored noise tensor) at the paper's configuration, for comparison.
#include "bench_mppi.hpp"

#include "../../tests/firmware/reference_ibvs.hpp"

using namespace mppi_vs;
using mppi_vs::bench::BM_MppiStep;
using mppi_vs::bench::IbvsJointTermModel;

namespace {
using bench::make_model;
using bench::task113_frame;
using bench::time_steps;

// MPPI-IBVS at the paper's size, one thread, for each L_hat case (the argument).
// CASE #2 and #3 read L(s*, Z*) in the lane loop; this guards their vectorization.
void BM_MppiIbvsCase(benchmark::State& state) {
  mppi::IbvsModel m = make_model<mppi::IbvsModel>();
  m.l_case = static_cast<InteractionCase>(state.range(0));
  time_steps<mppi::IbvsModel, 2000, 175>(state, mppi::MppiParams{}, m, 1);
}

// MPPI-IBVS CASE #0 at the paper's size under the paper's profile (Table I's
// sampler: no antithetic pairs, no noise-free sample, no groups, a fixed
// temperature): the step bench/peers/numpy_mppi_ibvs.py writes in numpy.
void BM_MppiIbvsPaperProfile(benchmark::State& state) {
  time_steps<mppi::IbvsModel, 2000, 175>(state, mppi::paper_params(), make_model<mppi::IbvsModel>(),
                                         static_cast<int>(state.range(0)));
}

void BM_GaussianLanes(benchmark::State& state) {
  mppi::GaussianLanes<16> g;
  g.seed(1, 2, 0);
  alignas(64) float z0[16], z1[16];
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop idiom
    g.next_pair(z0, z1);
    benchmark::DoNotOptimize(z0);
    benchmark::DoNotOptimize(z1);
  }
  state.SetItemsProcessed(state.iterations() * 32);  // normal numbers
}

// The reference MPPI of the tests on the IBVS model (double, stored noise).
void BM_ReferenceMppiIbvs(benchmark::State& state) {
  const auto cam = CameraIntrinsics<double>::paper();
  auto fq = test::reference_ibvs(make_target(paper_desired_pose_1<double>(), paper_object_points<double>(), cam), cam,
                                 InteractionCase::kCurrent);
  const int K = static_cast<int>(state.range(0)), T = static_cast<int>(state.range(1));
  test::ReferenceMppi ref(K, T, mppi::paper_params(), std::move(fq.first), std::move(fq.second));
  const Eigen::VectorXd x0 = test::reference_ibvs_state(task113_frame());
  for (auto _ : state) benchmark::DoNotOptimize(ref.solve(x0));  // NOLINT(clang-analyzer-deadcode.DeadStores)
  state.SetItemsProcessed(state.iterations() * K * T);
}
}  // namespace

#define MPPI_VS_SCHEME(MODEL)                       \
  BENCHMARK_TEMPLATE(BM_MppiStep, MODEL, 2000, 175) \
      ->ArgName("threads")                          \
      ->Arg(1)                                      \
      ->Arg(2)                                      \
      ->Unit(benchmark::kMillisecond)               \
      ->UseRealTime()
MPPI_VS_SCHEME(mppi::IbvsModel);
MPPI_VS_SCHEME(IbvsJointTermModel);
MPPI_VS_SCHEME(mppi::Dvs3dModel);
MPPI_VS_SCHEME(mppi::PbvsModel<mppi::PbvsVisibility::kNone>);
MPPI_VS_SCHEME(mppi::PbvsModel<mppi::PbvsVisibility::kEq17>);
MPPI_VS_SCHEME(mppi::PbvsModel<mppi::PbvsVisibility::kEq18>);

// The K x T grid of each scheme: bench_mppi_grid_*.cpp.

BENCHMARK(BM_MppiIbvsCase)->ArgName("case")->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MppiIbvsPaperProfile)->ArgName("threads")->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GaussianLanes);
BENCHMARK(BM_ReferenceMppiIbvs)->Args({2000, 175})->Unit(benchmark::kMillisecond)->Iterations(3);
