// MPPI-3DVS's controllers, one per size of kMppiSizes.
#include "controllers_mppi.hpp"
#include "mppi_vs/firmware/mppi/dvs3d_model.hpp"

namespace mppi_vs::sim::detail {

std::unique_ptr<HostController> make_mppi_3dvs(const TaskSpec& spec, const VisualTarget<float>& target,
                                               const CameraIntrinsics<float>& cam_hat, std::string* error) {
  mppi::Dvs3dModel m;
  set_joint_term(spec, m.joints);
  m.image.enabled = spec.mppi.image_term;
  m.image.cam = cam_hat;
  m.ancillary.gain = static_cast<float>(spec.mppi.ancillary_gain);
  m.set_target(target);
  return build_for_size(spec, m, cam_hat, error);
}

}  // namespace mppi_vs::sim::detail
