// Explicit instantiation of the firmware templates for the board's scalar
// (float), so that the whole firmware compiles under the firmware flags
// (-fno-exceptions -fno-rtti) on every target, model/ included.
#include "mppi_vs/firmware/classical.hpp"
#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/firmware/mppi/pbvs_model.hpp"
#include "mppi_vs/model/afma6.hpp"

namespace mppi_vs {

template class ClassicalIbvs<float>;
template class Classical3dvs<float>;
template class ClassicalPbvs<float>;
template struct DepthEstimator<float>;

// The MPPI schemes at a small configuration: the same code as every other K, T.
template class mppi::MppiController<mppi::IbvsModel, 64, 16>;
template class mppi::MppiController<mppi::Dvs3dModel, 64, 16>;
template class mppi::MppiController<mppi::PbvsModel<mppi::PbvsVisibility::kNone>, 64, 16>;
template class mppi::MppiController<mppi::PbvsModel<mppi::PbvsVisibility::kEq17>, 64, 16>;
template class mppi::MppiController<mppi::PbvsModel<mppi::PbvsVisibility::kEq18>, 64, 16>;

// Model functions used on the board.
template Mat3<float> rotation_from_thetau<float>(const Vec3<float>&);
template Vec3<float> thetau_from_rotation<float>(const Mat3<float>&);
template Pose<float> se3_exp<float>(const Vec6<float>&, float);
template Mat6<float> interaction_pbvs<float>(const Pose<float>&);
template Mat6<float> afma6::eJe<float>(const afma6::Joints<float>&);
template afma6::IkResult<float> afma6::inverse_kinematics<float>(const Pose<float>&, const afma6::Joints<float>&,
                                                                 const afma6::JointLimits<float>&);

}  // namespace mppi_vs
