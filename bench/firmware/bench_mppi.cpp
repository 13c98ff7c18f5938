// MPPI throughput. One control step (both passes) per iteration; items =
// sample-steps (K x T), so items_per_second is the sample-steps per second
// of the community's throughput figure.
//   - every scheme at the paper's configuration, 1 and 2 threads;
//   - MPPI-IBVS CASE #0 over K in {100, 500, 1000, 2000, 4000} x T in {50, 175, 250};
//   - MPPI-IBVS under the paper's profile (the numpy peer's step);
//   - the Gaussian generator alone;
//   - the straightforward reference MPPI of the tests (double, dynamic Eigen,
//     stored noise tensor) at the paper's configuration, for comparison.
#include <benchmark/benchmark.h>

#include <memory>
#include <type_traits>
#include <utility>

#include "../../tests/firmware/reference_ibvs.hpp"
#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/firmware/mppi/pbvs_model.hpp"
#include "mppi_vs/model/afma6.hpp"
#include "mppi_vs/model/interaction.hpp"
#include "mppi_vs/platform/host/thread_pool.hpp"

using namespace mppi_vs;

namespace {
const auto kCam = CameraIntrinsics<float>::paper();

FeatureFrame<float> task113_frame() {
  FeatureFrame<float> f;
  f.cMo = pose_from_paper(0.44f, -0.23f, -1.35f, 10.95f, -20.48f, -50.15f).inverse();
  for (std::size_t i = 0; i < kNumPoints; ++i) {
    f.cP[i] = f.cMo.apply(paper_object_points<float>()[i]);
    f.uv[i] = kCam.project(f.cP[i]);
  }
  return f;
}
VisualTarget<float> target() { return make_target(paper_desired_pose_1<float>(), paper_object_points<float>(), kCam); }

template <class Model>
Model make_model();
template <>
mppi::IbvsModel make_model<mppi::IbvsModel>() {
  return mppi::make_ibvs_model(target(), kCam);
}
// MPPI-IBVS with the joint-limit term on: the joints mid-range (no sample
// reaches a limit, the common case), the map of the Afma6 there.
struct IbvsJointTermModel : mppi::IbvsModel {};
template <>
IbvsJointTermModel make_model<IbvsJointTermModel>() {
  IbvsJointTermModel m;
  static_cast<mppi::IbvsModel&>(m) = make_model<mppi::IbvsModel>();
  m.joints.enabled = true;
  const auto limits = afma6::JointLimits<double>::legacy();
  const afma6::Joints<double> q = 0.5 * (limits.q_min + limits.q_max);
  m.joints.set_bounds(limits, 0.02);
  m.joints.set_joints(q.cast<float>(), afma6::qdot_of_camera_twist(q).cast<float>());
  return m;
}
template <>
mppi::Dvs3dModel make_model<mppi::Dvs3dModel>() {
  mppi::Dvs3dModel m;
  m.set_target(target());
  return m;
}
template <mppi::PbvsVisibility V>
mppi::PbvsModel<V> make_pbvs() {
  mppi::PbvsModel<V> m;
  m.set_target(target(), kCam);
  return m;
}
template <>
mppi::PbvsModel<mppi::PbvsVisibility::kNone> make_model() {
  return make_pbvs<mppi::PbvsVisibility::kNone>();
}
template <>
mppi::PbvsModel<mppi::PbvsVisibility::kEq17> make_model() {
  return make_pbvs<mppi::PbvsVisibility::kEq17>();
}
template <>
mppi::PbvsModel<mppi::PbvsVisibility::kEq18> make_model() {
  return make_pbvs<mppi::PbvsVisibility::kEq18>();
}

// Times control steps of a K x T controller of the model with params on
// `threads` workers; items = sample-steps.
template <class Model, int K, int T>
void time_steps(benchmark::State& state, const mppi::MppiParams& params, const Model& model, int threads) {
  using Controller = mppi::MppiController<Model, K, T, 2>;
  auto c = std::make_unique<Controller>();
  if (c->configure(params, model, kCam) != Status::kOk) state.SkipWithError("configure");
  const auto f = task113_frame();
  c->reset(f);
  platform::ThreadPool pool(threads);
  Vec6<float> v;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop idiom
    benchmark::DoNotOptimize(c->step(f, v, pool));
    benchmark::DoNotOptimize(v.data());
  }
  state.SetItemsProcessed(state.iterations() * K * T);
  state.counters["sizeof_controller_bytes"] = static_cast<double>(sizeof(Controller));
}

template <class Model, int K, int T>
void BM_MppiStep(benchmark::State& state) {
  mppi::MppiParams p;
  p.lambda = static_cast<float>(Model::kPaperLambda);
  time_steps<Model, K, T>(state, p, make_model<Model>(), static_cast<int>(state.range(0)));
}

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

// The K x T grid, one thread, for each scheme (PBVS without a visibility term;
// its variants at the paper's size above).
#define MPPI_VS_GRID_POINT(MODEL, K, T) \
  BENCHMARK_TEMPLATE(BM_MppiStep, MODEL, K, T)->ArgName("threads")->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()
#define MPPI_VS_GRID(MODEL)             \
  MPPI_VS_GRID_POINT(MODEL, 100, 50);   \
  MPPI_VS_GRID_POINT(MODEL, 100, 175);  \
  MPPI_VS_GRID_POINT(MODEL, 100, 250);  \
  MPPI_VS_GRID_POINT(MODEL, 500, 50);   \
  MPPI_VS_GRID_POINT(MODEL, 500, 175);  \
  MPPI_VS_GRID_POINT(MODEL, 500, 250);  \
  MPPI_VS_GRID_POINT(MODEL, 1000, 50);  \
  MPPI_VS_GRID_POINT(MODEL, 1000, 175); \
  MPPI_VS_GRID_POINT(MODEL, 1000, 250); \
  MPPI_VS_GRID_POINT(MODEL, 2000, 50);  \
  MPPI_VS_GRID_POINT(MODEL, 2000, 250); \
  MPPI_VS_GRID_POINT(MODEL, 4000, 50);  \
  MPPI_VS_GRID_POINT(MODEL, 4000, 175); \
  MPPI_VS_GRID_POINT(MODEL, 4000, 250)
MPPI_VS_GRID(mppi::IbvsModel);
MPPI_VS_GRID(mppi::Dvs3dModel);
MPPI_VS_GRID(mppi::PbvsModel<mppi::PbvsVisibility::kNone>);

BENCHMARK(BM_MppiIbvsCase)->ArgName("case")->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MppiIbvsPaperProfile)->ArgName("threads")->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GaussianLanes);
BENCHMARK(BM_ReferenceMppiIbvs)->Args({2000, 175})->Unit(benchmark::kMillisecond)->Iterations(3);
