#include "mppi_vs/sim/controllers.hpp"

namespace mppi_vs::sim {

namespace {

template <class Law>
struct ClassicalController final : HostController {
  Law law;
  Status reset(const FeatureFrame<float>& f) override { return law.reset(f); }
  Status step(const FeatureFrame<float>& f, std::uint64_t, Vec6<float>& v, const Deadline& d) override {
    return law.step(f, v, d);
  }
  void observe_applied_twist(const Vec6<float>& v) override { law.observe_applied_twist(v); }
};

template <class Law>
std::unique_ptr<HostController> make_classical(const ClassicalParams<float>& p, const VisualTarget<float>& target,
                                               std::string* error) {
  auto c = std::make_unique<ClassicalController<Law>>();
  if (c->law.configure(p, target) != Status::kOk) {
    if (error) *error = "invalid parameters of the classical law";
    return nullptr;
  }
  return c;
}

}  // namespace

std::unique_ptr<HostController> make_controller(const TaskSpec& spec, const VisualTarget<float>& target,
                                                const CameraIntrinsics<float>& cam_hat, std::string* error) {
  if (is_mppi(spec.scheme)) return make_mppi_controller(spec, target, cam_hat, error);
  ClassicalParams<float> p;
  p.lambda = static_cast<float>(effective_lambda(spec));
  p.dt = static_cast<float>(spec.dt);
  p.l_case = spec.l_case;
  p.measured_depth = spec.measured_depth;
  p.cam_hat = cam_hat;
  const TwistBounds bounds = law_twist_bounds(spec);
  p.v_max = static_cast<float>(bounds.v_max);
  p.w_max = static_cast<float>(bounds.w_max);
  switch (spec.scheme) {
    case Scheme::kClassicalIbvs: return make_classical<ClassicalIbvs<float>>(p, target, error);
    case Scheme::kClassical3dvs: return make_classical<Classical3dvs<float>>(p, target, error);
    case Scheme::kClassicalPbvs: return make_classical<ClassicalPbvs<float>>(p, target, error);
    case Scheme::kMppiIbvs:
    case Scheme::kMppi3dvs:
    case Scheme::kMppiPbvs: break;  // is_mppi above
  }
  if (error) *error = "unknown scheme";
  return nullptr;
}

}  // namespace mppi_vs::sim
