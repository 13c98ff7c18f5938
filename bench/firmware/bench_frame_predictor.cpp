// The frame predictor's cost per control period (frame_predictor.hpp): the
// move of the estimate by the executed twist (every period), and a frame's
// correction captured now (the nominal path), 7 periods ago (140 ms late),
// or with a point hidden; beside a board step's 8.8 ms on the M7 model.
#include <benchmark/benchmark.h>

#include "mppi_vs/firmware/frame_predictor.hpp"
#include "mppi_vs/model/scene.hpp"

using namespace mppi_vs;

namespace {

FeatureFrame<float> frame_at(const Pose<double>& oMc) {
  const auto cam = CameraIntrinsics<double>::paper();
  const Pose<double> cMo = oMc.inverse();
  FeatureFrame<float> f;
  for (std::size_t i = 0; i < kNumPoints; ++i) {
    const Vec3<double> cP = cMo.apply(paper_object_points<double>()[i]);
    f.cP[i] = cP.cast<float>();
    f.uv[i] = cam.project(cP).cast<float>();
  }
  f.cMo = cMo.cast<float>();
  return f;
}

// One period: advance, then correct with a frame age periods old (mask: its tracked points).
void BM_PredictorPeriod(benchmark::State& state) {
  const int age = static_cast<int>(state.range(0));
  const auto mask = static_cast<std::uint32_t>(state.range(1));
  FramePredictor<16> p;
  if (p.configure({}, CameraIntrinsics<float>::paper(), 0.02f, true) != Status::kOk) state.SkipWithError("configure");
  FeatureFrame<float> f = frame_at(pose_from_paper(0.1, -0.05, -1.0, 5.0, -8.0, 30.0));
  std::array<float, kNumPoints> Z{};
  for (std::size_t i = 0; i < kNumPoints; ++i) Z[i] = f.cP[i](2);
  p.reset(f, Z);
  f.visible_mask = mask;
  Vec6<float> v;
  v << 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f;  // at rest: the frame stays within the gate
  for (auto _ : state) {
    p.advance(v, Z);
    benchmark::DoNotOptimize(p.correct(f, age, Z));
    benchmark::DoNotOptimize(p.estimate());
  }
}
BENCHMARK(BM_PredictorPeriod)->Args({0, 0xF})->Args({7, 0xF})->Args({0, 0xD});

}  // namespace
