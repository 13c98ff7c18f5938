// An MPPI visual-servoing controller: the MPPI core plus what runs around it
// on the board, with the same shape as the classical laws (reset with the
// first frame, step per frame, observe_applied_twist from odometry), and
// beyond them a frame predictor (frame_predictor.hpp): it servos on late
// frames, bridges lost ones and predicts hidden points, within bounds.
#pragma once

#include "mppi_vs/firmware/depth_estimator.hpp"
#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/firmware/frame_predictor.hpp"
#include "mppi_vs/firmware/mppi/core.hpp"
#include "mppi_vs/firmware/mppi/model_traits.hpp"

namespace mppi_vs::mppi {

template <class Model, int K, int T, int W = 1>
class MppiController {
 public:
  using Core = MppiCore<Model, K, T, W>;

  /// The control loop hands this controller the periods without a usable
  /// frame (bridge()) and the frames with hidden points (control_loop.hpp).
  static constexpr bool kBridgesFrames = true;

  /// cam_hat: the controller's intrinsics, for the depth propagation and
  /// the prediction.
  Status configure(const MppiParams& params, const Model& model, const CameraIntrinsics<float>& cam_hat,
                   const FramePredictionParams& prediction = {}) {
    cam_hat_ = cam_hat;
    initialized_ = false;
    configured_ = false;
    if (!cam_hat.valid()) return Status::kInvalidParameter;
    Status s = core_.configure(params, model);
    if (s == Status::kOk)
      s = predictor_.configure(prediction, cam_hat, params.dt, ModelUsesDepthEstimate<Model>::value);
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
    predictor_.reset(first, depth_.Z);
    last_uv_ = first.uv;
    initialized_ = true;
    return Status::kOk;
  }

  /// One period: v_c [m/s, rad/s, camera frame]; zero on any error, the
  /// core's fallback on kDeadlineOverrun (core.hpp). kInvalidDepth if the
  /// model takes the depth estimate and it is not finite and positive (the
  /// control loop then restarts the controller from the next good frame).
  /// The frame taken as captured this period.
  template <class Executor>
  Status step(const FeatureFrame<float>& frame, Vec6<float>& v_c, Executor& executor,
              const Deadline& deadline = Deadline::none()) {
    return step(frame, frame.stamp_ns, v_c, executor, deadline);
  }
  Status step(const FeatureFrame<float>& frame, Vec6<float>& v_c, const Deadline& deadline = Deadline::none()) {
    SerialExecutor serial;
    return step(frame, frame.stamp_ns, v_c, serial, deadline);
  }

  /// A period at now_ns [ns, the frame's clock] with a frame that passed the
  /// guard, possibly late or with hidden points: with prediction on, it is
  /// moved to now and its hidden points predicted (a frame too old or with
  /// too few points is bridged as if none had come); off, it is servoed as
  /// it is and must be complete.
  template <class Executor>
  Status step(const FeatureFrame<float>& frame, std::uint64_t now_ns, Vec6<float>& v_c, Executor& executor,
              const Deadline& deadline = Deadline::none()) {
    v_c.setZero();
    if (!configured_) return Status::kInvalidParameter;
    if (!initialized_) return Status::kNotInitialized;
    if (!predictor_.params().enabled) return servo(frame, v_c, executor, deadline);
    predictor_.begin_period();
    if (const Status s = validate_tracked(frame); s != Status::kOk) return s;
    if constexpr (ModelUsesDepthEstimate<Model>::value)
      if (!depth_.valid()) return Status::kInvalidDepth;  // the prediction lifts with it
    const Status s = predictor_.correct(frame, predictor_.age_periods(frame.stamp_ns, now_ns), depth_.Z);
    if (s != Status::kOk) return bridge(s, v_c, executor, deadline);
    return servo(predictor_.estimate(), v_c, executor, deadline);
  }
  Status step(const FeatureFrame<float>& frame, std::uint64_t now_ns, Vec6<float>& v_c,
              const Deadline& deadline = Deadline::none()) {
    SerialExecutor serial;
    return step(frame, now_ns, v_c, serial, deadline);
  }

  /// A period without a usable frame, for why (kNoFrame, kStaleFrame, ...):
  /// servos on the prediction while it is within its bounds; else why (or
  /// kFeatureLost for a point hidden too long) and zero.
  template <class Executor>
  Status bridge(Status why, Vec6<float>& v_c, Executor& executor, const Deadline& deadline = Deadline::none()) {
    v_c.setZero();
    if (!configured_) return Status::kInvalidParameter;
    if (!initialized_) return Status::kNotInitialized;
    if (!predictor_.params().enabled) return why;
    predictor_.begin_period();
    if constexpr (ModelUsesDepthEstimate<Model>::value)
      if (!depth_.valid()) return Status::kInvalidDepth;
    const Status s = predictor_.bridge(why);
    if (s != Status::kOk) return s;
    return servo(predictor_.estimate(), v_c, executor, deadline);
  }
  Status bridge(Status why, Vec6<float>& v_c, const Deadline& deadline = Deadline::none()) {
    SerialExecutor serial;
    return bridge(why, v_c, serial, deadline);
  }

  /// The twist the robot executed over the last period: moves the
  /// prediction, then propagates the depths.
  void observe_applied_twist(const Vec6<float>& v_applied) {
    if (!initialized_) return;
    core_.set_executed_twist(v_applied);
    predictor_.advance(v_applied, depth_.Z);
    depth_.propagate(v_applied, last_uv_, cam_hat_, core_.params().dt);
  }

  /// The joints q [m, rad] the encoders read this period, before step(), for
  /// a model with a joint-limit term (model_traits.hpp; its status, e.g.
  /// kJointOutOfRange, refuses the next step); kOk for a model without one,
  /// so that one control loop serves every scheme. The joints' type is the
  /// model's (the robot is named there, not here).
  template <class Joints>
  Status observe_joints(const Joints& q) {
    if constexpr (ModelHasJointTerm<Model>::value) {
      return core_.model_inputs().observe_joints(q);
    } else {
      static_cast<void>(q);
      return Status::kOk;
    }
  }

  const Core& core() const { return core_; }
  const DepthEstimator<float>& depth() const { return depth_; }
  /// What the last period's state was made of (measured, moved, predicted).
  /// Without prediction: the default report (a frame used, nothing predicted).
  PredictionReport prediction() const { return predictor_.params().enabled ? predictor_.report() : PredictionReport{}; }

 private:
  template <class Executor>
  Status servo(const FeatureFrame<float>& frame, Vec6<float>& v_c, Executor& executor, const Deadline& deadline) {
    const Status s = validate_frame(frame);
    if (s != Status::kOk) return s;
    if constexpr (ModelUsesDepthEstimate<Model>::value)
      if (!depth_.valid()) return Status::kInvalidDepth;
    float x0[Model::kStateDim];
    core_.model().make_state(frame, depth_.Z, x0);
    last_uv_ = frame.uv;
    return core_.solve(x0, v_c, executor, deadline);
  }

  Core core_;
  DepthEstimator<float> depth_;
  FramePredictor<> predictor_;
  CameraIntrinsics<float> cam_hat_;
  std::array<Vec2<float>, kNumPoints> last_uv_{};
  bool configured_ = false;
  bool initialized_ = false;
};

}  // namespace mppi_vs::mppi
