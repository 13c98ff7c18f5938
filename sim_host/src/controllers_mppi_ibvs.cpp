// MPPI-IBVS's controllers, one per size of kMppiSizes.
#include "controllers_mppi.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"

namespace mppi_vs::sim::detail {

std::unique_ptr<HostController> make_mppi_ibvs(const TaskSpec& spec, const VisualTarget<float>& target,
                                               const CameraIntrinsics<float>& cam_hat, std::string* error) {
  mppi::IbvsModel m = mppi::make_ibvs_model(target, cam_hat, spec.l_case);
  m.z_max = static_cast<float>(spec.mppi.z_max);
  set_joint_term(spec, m.joints);
  m.ancillary.gain = static_cast<float>(spec.mppi.ancillary_gain);
  return build_for_size(spec, m, cam_hat, error);
}

}  // namespace mppi_vs::sim::detail
