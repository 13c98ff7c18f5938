// The firmware controllers behind one host-side interface, built from a task.
#pragma once

#include <limits>
#include <memory>
#include <string>

#include "mppi_vs/firmware/frame_predictor.hpp"
#include "mppi_vs/model/afma6.hpp"
#include "mppi_vs/sim/task.hpp"

namespace mppi_vs::sim {

/// Every controller takes the loop's bridging calls (control_loop.hpp): the
/// MPPI controllers predict; the classical laws, the baselines, keep the stop
/// policy (a late frame is servoed as it is, a frame with a hidden point and
/// a period without a frame command zero).
struct HostController {
  static constexpr bool kBridgesFrames = true;
  virtual ~HostController() = default;
  virtual Status reset(const FeatureFrame<float>& f) = 0;
  /// A frame that passed the guard, at the loop's time now_ns [ns].
  virtual Status step(const FeatureFrame<float>& f, std::uint64_t now_ns, Vec6<float>& v, const Deadline& deadline) = 0;
  /// A period without a usable frame, for why: zero and why, unless the
  /// controller predicts.
  virtual Status bridge(Status why, Vec6<float>& v, const Deadline& /*deadline*/) {
    v.setZero();
    return why;
  }
  virtual PredictionReport prediction() const { return {}; }
  virtual void observe_applied_twist(const Vec6<float>& v) = 0;
  /// The robot's joints this period [m, rad]; used by MPPI-IBVS's joint-limit
  /// term (kNonFiniteInput for a non-finite q there), kOk for the others.
  virtual Status observe_joints(const afma6::Joints<double>& /*q*/) { return Status::kOk; }
  /// MPPI only: effective sample size of the last step (0 otherwise).
  virtual double effective_samples() const { return 0.0; }
  /// MPPI only: the temperature of the last step's weights (adaptive: the
  /// one that met the ESS target); NaN otherwise.
  virtual double temperature() const { return std::numeric_limits<double>::quiet_NaN(); }
};

/// The controller of a task, or nullptr with the reason in error.
std::unique_ptr<HostController> make_controller(const TaskSpec& spec, const VisualTarget<float>& target,
                                                const CameraIntrinsics<float>& cam_hat, std::string* error);

/// An MPPI size: K samples, T horizon steps (both compile-time in the firmware).
struct MppiSize {
  int K, T;
};
/// The sizes the simulator is compiled for, the one list of them: each costs
/// five model instantiations, so only sizes that a test, benchmark or
/// campaign row runs are here (the board images compile their own).
inline constexpr MppiSize kMppiSizes[] = {
    {2000, 175},  // Table I (Tests 1-4, 6-8, 11-28)
    {1000, 250},  // Test 5, t_p = 5 s
    {2000, 50},   // Test 9, t_p = 1 s
    {100, 175},   // Test 10
    {128, 64},    // the simulator's MPPI tests
    {64, 56},     // the board's size (default profile)
    {32, 20},     // smoke runs
};

/// Whether K x T is in kMppiSizes.
bool is_compiled_size(int K, int T);
/// "no compiled MPPI configuration K=33 T=20; compiled (K x T): 2000x175 ...".
std::string unsupported_size_message(int K, int T);

std::unique_ptr<HostController> make_mppi_controller(const TaskSpec& spec, const VisualTarget<float>& target,
                                                     const CameraIntrinsics<float>& cam_hat, std::string* error);

}  // namespace mppi_vs::sim
