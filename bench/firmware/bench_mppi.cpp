// One MPPI control step (both passes) per iteration; items = sample-steps
// (K x T), so items_per_second is the sample-steps per second of the
// community's throughput figure.
#include <benchmark/benchmark.h>

#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/platform/host/thread_pool.hpp"

using namespace mppi_vs;

namespace {
FeatureFrame<float> frame_at(const Pose<float>& oMc) {
  FeatureFrame<float> f;
  f.cMo = oMc.inverse();
  const auto cam = CameraIntrinsics<float>::paper();
  for (std::size_t i = 0; i < kNumPoints; ++i) {
    f.cP[i] = f.cMo.apply(paper_object_points<float>()[i]);
    f.uv[i] = cam.project(f.cP[i]);
  }
  return f;
}

template <int K, int T>
void BM_MppiIbvsCase0Step(benchmark::State& state) {
  using Controller = mppi::MppiController<mppi::IbvsModel, K, T, 4>;
  static Controller c;  // static: the paper configuration's workspace is large for a stack
  const auto cam = CameraIntrinsics<float>::paper();
  mppi::IbvsModel m;
  m.cam_hat = cam;
  m.set_target(make_target(paper_desired_pose_1<float>(), paper_object_points<float>(), cam));
  c.configure(mppi::MppiParams{}, m, cam);
  const auto f = frame_at(pose_from_paper(0.44f, -0.23f, -1.35f, 10.95f, -20.48f, -50.15f));
  c.reset(f);
  platform::ThreadPool pool(static_cast<int>(state.range(0)));
  Vec6<float> v;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.step(f, v, pool));
    benchmark::DoNotOptimize(v.data());
  }
  state.SetItemsProcessed(state.iterations() * K * T);
  state.counters["sizeof_controller_bytes"] = static_cast<double>(sizeof(Controller));
}
}  // namespace

BENCHMARK_TEMPLATE(BM_MppiIbvsCase0Step, 2000, 175)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_TEMPLATE(BM_MppiIbvsCase0Step, 128, 64)
    ->ArgName("threads")
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
