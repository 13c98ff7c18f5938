// The MPPI controllers of the simulator, private to controllers_mppi*.cpp:
// one template over (model, K, T), built for each size of kMppiSizes
// (controllers.hpp). The schemes' translation units are split so that each
// compiles its own instantiations (in parallel, and none takes minutes).
#pragma once

#include <iterator>
#include <memory>
#include <string>

#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/platform/host/thread_pool.hpp"
#include "mppi_vs/sim/controllers.hpp"

namespace mppi_vs::sim::detail {

constexpr int kMaxThreads = 4;

template <class Model, int K, int T>
struct MppiHostController final : HostController {
  mppi::MppiController<Model, K, T, kMaxThreads> law;
  platform::ThreadPool pool;
  explicit MppiHostController(int threads) : pool(threads) {}
  Status reset(const FeatureFrame<float>& f) override { return law.reset(f); }
  Status step(const FeatureFrame<float>& f, std::uint64_t now_ns, Vec6<float>& v, const Deadline& d) override {
    return law.step(f, now_ns, v, pool, d);
  }
  Status bridge(Status why, Vec6<float>& v, const Deadline& d) override { return law.bridge(why, v, pool, d); }
  PredictionReport prediction() const override { return law.prediction(); }
  void observe_applied_twist(const Vec6<float>& v) override { law.observe_applied_twist(v); }
  Status observe_joints(const afma6::Joints<double>& q) override { return law.observe_joints(q); }
  double effective_samples() const override { return static_cast<double>(law.core().stats().effective_samples); }
  double temperature() const override { return static_cast<double>(law.core().stats().lambda); }
};

/// The core's parameters of a task (its MPPI spec and period).
mppi::MppiParams mppi_params(const TaskSpec& spec);

template <class Model, int K, int T>
std::unique_ptr<HostController> build(const TaskSpec& spec, const Model& model, const CameraIntrinsics<float>& cam_hat,
                                      std::string* error) {
  auto c = std::make_unique<MppiHostController<Model, K, T>>(spec.mppi.threads);
  if (c->law.configure(mppi_params(spec), model, cam_hat, spec.prediction) != Status::kOk) {
    if (error) *error = "invalid MPPI or prediction parameters";
    return nullptr;
  }
  return c;
}

/// The joint-limit term of every scheme (--[no-]joint-limit-term, --joint-margin).
void set_joint_term(const TaskSpec& spec, mppi::JointLimitTerm& joints);

// The build for the spec's K x T: kMppiSizes[I] or a later entry.
template <class Model, std::size_t I = 0>
std::unique_ptr<HostController> build_for_size(const TaskSpec& spec, const Model& model,
                                               const CameraIntrinsics<float>& cam_hat, std::string* error) {
  if constexpr (I < std::size(kMppiSizes)) {
    constexpr MppiSize size = kMppiSizes[I];
    if (spec.mppi.samples == size.K && spec.mppi.horizon == size.T)
      return build<Model, size.K, size.T>(spec, model, cam_hat, error);
    return build_for_size<Model, I + 1>(spec, model, cam_hat, error);
  } else {
    if (error) *error = unsupported_size_message(spec.mppi.samples, spec.mppi.horizon);
    return nullptr;
  }
}

/// Each scheme's controller (its model set up from the task), one translation unit each.
std::unique_ptr<HostController> make_mppi_ibvs(const TaskSpec& spec, const VisualTarget<float>& target,
                                               const CameraIntrinsics<float>& cam_hat, std::string* error);
std::unique_ptr<HostController> make_mppi_3dvs(const TaskSpec& spec, const VisualTarget<float>& target,
                                               const CameraIntrinsics<float>& cam_hat, std::string* error);
std::unique_ptr<HostController> make_mppi_pbvs(const TaskSpec& spec, const VisualTarget<float>& target,
                                               const CameraIntrinsics<float>& cam_hat, std::string* error);

}  // namespace mppi_vs::sim::detail
