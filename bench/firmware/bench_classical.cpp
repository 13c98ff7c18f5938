// Cost of one control step of the classical laws (float, as on the board).
#include <benchmark/benchmark.h>

#include "mppi_vs/firmware/classical.hpp"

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

template <class Law>
void BM_Step(benchmark::State& state) {
  ClassicalParams<float> p;
  p.l_case = static_cast<InteractionCase>(state.range(0));
  Law law;
  law.configure(p, make_target(paper_desired_pose_1<float>(), paper_object_points<float>(), p.cam_hat));
  const auto f = frame_at(pose_from_paper(0.44f, -0.23f, -1.35f, 10.95f, -20.48f, -50.15f));
  if (law.reset(f) != Status::kOk) state.SkipWithError("reset failed");
  Vec6<float> v;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop idiom
    benchmark::DoNotOptimize(law.step(f, v));
    benchmark::DoNotOptimize(v.data());
  }
}

void BM_PseudoInverse8x6(benchmark::State& state) {
  Mat<float, 8, 6> A;
  for (int k = 0; k < A.size(); ++k) A(k) = static_cast<float>((k * 37) % 11) - 5.0f + (k % 6 == 0 ? 1.0f : 0.0f);
  Mat<float, 6, 8> P;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop idiom
    benchmark::DoNotOptimize(pseudo_inverse(A, P));
    benchmark::DoNotOptimize(P.data());
  }
}
}  // namespace

BENCHMARK_TEMPLATE(BM_Step, ClassicalIbvs<float>)->DenseRange(0, 3)->ArgName("case");
BENCHMARK_TEMPLATE(BM_Step, Classical3dvs<float>)->Arg(0);
BENCHMARK_TEMPLATE(BM_Step, ClassicalPbvs<float>)->Arg(0);
BENCHMARK(BM_PseudoInverse8x6);
