// The firmware controllers behind one host-side interface, built from a task.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mppi_vs/model/afma6.hpp"
#include "mppi_vs/sim/episode.hpp"

namespace mppi_vs::sim {

struct HostController {
  virtual ~HostController() = default;
  virtual Status reset(const FeatureFrame<float>& f) = 0;
  virtual Status step(const FeatureFrame<float>& f, Vec6<float>& v, const Deadline& deadline) = 0;
  virtual void observe_applied_twist(const Vec6<float>& v) = 0;
  /// The robot's joints this period [m, rad]; used by MPPI-IBVS's joint-limit
  /// term (kNonFiniteInput for a non-finite q there), kOk for the others.
  virtual Status observe_joints(const afma6::Joints<double>& /*q*/) { return Status::kOk; }
  /// MPPI only: effective sample size of the last step (0 otherwise).
  virtual double effective_samples() const { return 0.0; }
};

/// The controller of a task, or nullptr with the reason in error.
std::unique_ptr<HostController> make_controller(const TaskSpec& spec, const VisualTarget<float>& target,
                                                const CameraIntrinsics<float>& cam_hat, std::string* error);

/// The MPPI configurations (K, T) compiled into the simulator.
const std::vector<std::pair<int, int>>& compiled_mppi_configs();

std::unique_ptr<HostController> make_mppi_controller(const TaskSpec& spec, const VisualTarget<float>& target,
                                                     const CameraIntrinsics<float>& cam_hat, std::string* error);

}  // namespace mppi_vs::sim
