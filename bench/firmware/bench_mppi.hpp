// What the bench_mppi translation units share: the task #113 frame, each
// scheme's model, and the timed control steps (bench_mppi.cpp says what is
// measured). The grid is split over three files so that no single one is
// the build's longest job.
#pragma once

#include <benchmark/benchmark.h>

#include <memory>
#include <type_traits>
#include <utility>

#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/firmware/mppi/pbvs_model.hpp"
#include "mppi_vs/model/afma6.hpp"
#include "mppi_vs/model/interaction.hpp"
#include "mppi_vs/platform/host/thread_pool.hpp"

namespace mppi_vs::bench {

inline const auto kCam = CameraIntrinsics<float>::paper();

inline FeatureFrame<float> task113_frame() {
  FeatureFrame<float> f;
  f.cMo = pose_from_paper(0.44f, -0.23f, -1.35f, 10.95f, -20.48f, -50.15f).inverse();
  for (std::size_t i = 0; i < kNumPoints; ++i) {
    f.cP[i] = f.cMo.apply(paper_object_points<float>()[i]);
    f.uv[i] = kCam.project(f.cP[i]);
  }
  return f;
}
inline VisualTarget<float> target() {
  return make_target(paper_desired_pose_1<float>(), paper_object_points<float>(), kCam);
}

template <class Model>
Model make_model();
template <>
inline mppi::IbvsModel make_model<mppi::IbvsModel>() {
  return mppi::make_ibvs_model(target(), kCam);
}
// MPPI-IBVS with the joint-limit term on: the joints mid-range (no sample
// reaches a limit, the common case), the map of the Afma6 there.
struct IbvsJointTermModel : mppi::IbvsModel {};
template <>
inline IbvsJointTermModel make_model<IbvsJointTermModel>() {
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
inline mppi::Dvs3dModel make_model<mppi::Dvs3dModel>() {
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
inline mppi::PbvsModel<mppi::PbvsVisibility::kNone> make_model() {
  return make_pbvs<mppi::PbvsVisibility::kNone>();
}
template <>
inline mppi::PbvsModel<mppi::PbvsVisibility::kEq17> make_model() {
  return make_pbvs<mppi::PbvsVisibility::kEq17>();
}
template <>
inline mppi::PbvsModel<mppi::PbvsVisibility::kEq18> make_model() {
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

}  // namespace mppi_vs::bench

// The K x T grid, one thread, for each scheme (PBVS without a visibility term;
// its variants at the paper's size in bench_mppi.cpp): bench_mppi_grid_*.cpp.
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
