// The controller configurations of the firmware image and of the
// cross-target hash test: MPPI-IBVS CASE #0 with the paper's parameters at
// the embedded size and at the paper's size, one worker (the board's), the
// embedded size with the joint-limit term, and the board's configuration:
// the embedded size with the default profile (MppiParams' defaults and the
// joint-limit term), and the same at the paper's K = 100, T = 175.
#pragma once

#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/scenario/replay.hpp"

namespace mppi_vs::scenario {

/// The embedded configuration: fits the board budget (see toolchain/README.md).
inline constexpr int kEmbeddedSamples = 64;
inline constexpr int kEmbeddedHorizon = 64;
using EmbeddedController = mppi::MppiController<mppi::IbvsModel, kEmbeddedSamples, kEmbeddedHorizon, 1>;
/// The board's configuration: the default profile's step (its ancillary
/// rollout, adaptive temperature and mixture terms) at K = 64, T = 56 fits the
/// 20 ms period with 30 % margin on the Cortex-M7 timing model; at 64 x 64 it
/// does not (toolchain/README.md).
inline constexpr int kBoardSamples = 64;
inline constexpr int kBoardHorizon = 56;
using BoardController = mppi::MppiController<mppi::IbvsModel, kBoardSamples, kBoardHorizon, 1>;
/// The paper's smallest size that servos (its Test 10: K = 100, T = 175) in
/// the board's configuration (default profile, joint-limit term): the size
/// the Cortex-M7 is to run in 16 ms (toolchain/README.md gives its cycles).
/// K is not a multiple of the 16-lane block: the last block is partial.
inline constexpr int kK100Samples = 100;
inline constexpr int kK100Horizon = 175;
using K100Controller = mppi::MppiController<mppi::IbvsModel, kK100Samples, kK100Horizon, 1>;
/// The paper's configuration (Table I).
using PaperController = mppi::MppiController<mppi::IbvsModel, 2000, 175, 1>;

/// The recorded target of a scenario.
struct Target {
  float uv[2 * kNumPoints];
  float cP[3 * kNumPoints];
  float cdRo[9];
  float cdto[3];
};

inline VisualTarget<float> target_of(const Target& t) {
  VisualTarget<float> v;
  unpack(t.uv, t.cP, t.cdRo, t.cdto, v.uv, v.cP, v.cdMo);
  return v;
}

/// MPPI-IBVS CASE #0 with params (default: Table I), seed 1, paper camera;
/// with joint_term, the joint-limit term on the legacy Afma6 limits less
/// 0.02 m / rad.
template <class Controller>
Status configure_ibvs_case0(Controller& c, const VisualTarget<float>& target, bool joint_term = false,
                            const mppi::MppiParams& params = mppi::paper_params()) {
  const auto cam = CameraIntrinsics<float>::paper();
  mppi::IbvsModel m = mppi::make_ibvs_model(target, cam, InteractionCase::kCurrent);
  m.joints.enabled = joint_term;
  m.joints.set_bounds(afma6::JointLimits<double>::legacy(), 0.02);
  return c.configure(params, m, cam);
}
/// The same with a recorded target.
template <class Controller>
Status configure_ibvs_case0(Controller& c, const Target& target, bool joint_term = false,
                            const mppi::MppiParams& params = mppi::paper_params()) {
  return configure_ibvs_case0(c, target_of(target), joint_term, params);
}

/// The board's configuration: the default profile with the joint-limit term.
template <class Controller, class AnyTarget>
Status configure_ibvs_default(Controller& c, const AnyTarget& target) {
  return configure_ibvs_case0(c, target, true, mppi::MppiParams{});
}

/// The joint-term configuration's constant joint reading [m, rad]: mid-range,
/// with q0 5 mm inside the term's bound, so that the term binds on the
/// replay. A check of the term's bits (the map's pseudo-inverse in double,
/// the joint rows of the rollout) on every target, not a physical trajectory.
inline afma6::Joints<double> joint_term_reading() {
  const auto limits = afma6::JointLimits<double>::legacy();
  afma6::Joints<double> q = 0.5 * (limits.q_min + limits.q_max);
  q(0) = limits.q_max(0) - 0.025;
  return q;
}

}  // namespace mppi_vs::scenario
