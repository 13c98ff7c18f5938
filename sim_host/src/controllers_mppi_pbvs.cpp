// MPPI-PBVS's controllers (no visibility term, eq. 17, eq. 18), one per size
// of kMppiSizes.
#include "controllers_mppi.hpp"
#include "mppi_vs/firmware/mppi/pbvs_model.hpp"

namespace mppi_vs::sim::detail {

namespace {
template <mppi::PbvsVisibility kVisibility>
std::unique_ptr<HostController> make(const TaskSpec& spec, const VisualTarget<float>& target,
                                     const CameraIntrinsics<float>& cam_hat, std::string* error) {
  mppi::PbvsModel<kVisibility> m;
  set_joint_term(spec, m.joints);
  if constexpr (kVisibility == mppi::PbvsVisibility::kEq18) {
    m.image.enabled = spec.mppi.image_term;
    m.q_weight = static_cast<float>(spec.mppi.pbvs_w1);
    m.w2 = static_cast<float>(spec.mppi.pbvs_w2);
  }
  m.ancillary.gain = static_cast<float>(spec.mppi.ancillary_gain);
  m.set_target(target, cam_hat);
  return build_for_size(spec, m, cam_hat, error);
}
}  // namespace

std::unique_ptr<HostController> make_mppi_pbvs(const TaskSpec& spec, const VisualTarget<float>& target,
                                               const CameraIntrinsics<float>& cam_hat, std::string* error) {
  switch (spec.mppi.visibility) {
    case mppi::PbvsVisibility::kEq17: return make<mppi::PbvsVisibility::kEq17>(spec, target, cam_hat, error);
    case mppi::PbvsVisibility::kEq18: return make<mppi::PbvsVisibility::kEq18>(spec, target, cam_hat, error);
    case mppi::PbvsVisibility::kNone: return make<mppi::PbvsVisibility::kNone>(spec, target, cam_hat, error);
  }
  if (error) *error = "unknown MPPI-PBVS visibility treatment";
  return nullptr;
}

}  // namespace mppi_vs::sim::detail
