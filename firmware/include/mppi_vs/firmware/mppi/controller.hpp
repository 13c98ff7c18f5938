// An MPPI visual-servoing controller: the MPPI core plus what runs around it
// on the board, with the same shape as the classical laws (reset with the
// first frame, step per frame, observe_applied_twist from odometry).
#pragma once

#include "mppi_vs/firmware/depth_estimator.hpp"
#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/firmware/mppi/core.hpp"
#include "mppi_vs/firmware/mppi/model_traits.hpp"
#include "mppi_vs/model/afma6.hpp"

namespace mppi_vs::mppi {

template <class Model, int K, int T, int W = 1>
class MppiController {
 public:
  using Core = MppiCore<Model, K, T, W>;

  /// cam_hat: the controller's intrinsics, for the depth propagation.
  Status configure(const MppiParams& params, const Model& model, const CameraIntrinsics<float>& cam_hat) {
    cam_hat_ = cam_hat;
    initialized_ = false;
    configured_ = false;
    if (!cam_hat.valid()) return Status::kInvalidParameter;
    const Status s = core_.configure(params, model);
    configured_ = s == Status::kOk;
    return s;
  }

  /// Starts servoing: zero control sequence, depths known at start from first.cP.
  Status reset(const FeatureFrame<float>& first) {
    if (!configured_) return Status::kInvalidParameter;
    const Status s = validate_frame(first);
    if (s != Status::kOk) return s;
    core_.reset();
    depth_.reset(first.cP);
    last_uv_ = first.uv;
    initialized_ = true;
    return Status::kOk;
  }

  /// One period: v_c [m/s, rad/s, camera frame]; zero on any error, the
  /// core's fallback on kDeadlineOverrun (core.hpp). kInvalidDepth if the
  /// model takes the depth estimate and it is not finite and positive (the
  /// control loop then restarts the controller from the next good frame).
  template <class Executor>
  Status step(const FeatureFrame<float>& frame, Vec6<float>& v_c, Executor& executor,
              const Deadline& deadline = Deadline::none()) {
    v_c.setZero();
    if (!configured_) return Status::kInvalidParameter;
    if (!initialized_) return Status::kNotInitialized;
    const Status s = validate_frame(frame);
    if (s != Status::kOk) return s;
    if constexpr (ModelUsesDepthEstimate<Model>::value)
      if (!depth_.valid()) return Status::kInvalidDepth;
    float x0[Model::kStateDim];
    core_.model().make_state(frame, depth_.Z, x0);
    last_uv_ = frame.uv;
    return core_.solve(x0, v_c, executor, deadline);
  }
  Status step(const FeatureFrame<float>& frame, Vec6<float>& v_c, const Deadline& deadline = Deadline::none()) {
    SerialExecutor serial;
    return step(frame, v_c, serial, deadline);
  }

  /// The twist the robot executed over the last period: propagates the depths.
  void observe_applied_twist(const Vec6<float>& v_applied) {
    if (initialized_) depth_.propagate(v_applied, last_uv_, cam_hat_, core_.params().dt);
  }

  /// The joints q [m, rad] the encoders read this period, before step(), for
  /// a model with a joint-limit term (model_traits.hpp; its status, e.g.
  /// kJointOutOfRange, refuses the next step); kOk for a model without one,
  /// so that one control loop serves every scheme.
  Status observe_joints(const afma6::Joints<double>& q) {
    if constexpr (ModelHasJointTerm<Model>::value) {
      return core_.model_inputs().observe_joints(q);
    } else {
      static_cast<void>(q);
      return Status::kOk;
    }
  }

  const Core& core() const { return core_; }
  const DepthEstimator<float>& depth() const { return depth_; }

 private:
  Core core_;
  DepthEstimator<float> depth_;
  CameraIntrinsics<float> cam_hat_;
  std::array<Vec2<float>, kNumPoints> last_uv_{};
  bool configured_ = false;
  bool initialized_ = false;
};

}  // namespace mppi_vs::mppi
