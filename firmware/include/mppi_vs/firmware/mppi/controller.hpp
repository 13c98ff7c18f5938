// An MPPI visual-servoing controller: the MPPI core plus what runs around it
// on the board, with the same shape as the classical laws (reset with the
// first frame, step per frame, observe_applied_twist from odometry).
#pragma once

#include <type_traits>
#include <utility>

#include "mppi_vs/firmware/depth_estimator.hpp"
#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/firmware/mppi/core.hpp"
#include "mppi_vs/model/afma6.hpp"

namespace mppi_vs::mppi {

namespace detail {
/// Whether a model has the joint-limit term (IbvsModel's joint_limits, q_lo, q_hi, kNoReading).
template <class M, class = void>
struct HasJointTerm : std::false_type {};
template <class M>
struct HasJointTerm<M, std::void_t<decltype(M::kNoReading), decltype(std::declval<const M&>().joint_limits)>>
    : std::true_type {};
}  // namespace detail

template <class Model, int K, int T, int W = 1>
class MppiController {
 public:
  using Core = MppiCore<Model, K, T, W>;

  /// cam_hat: the controller's intrinsics, for the depth propagation.
  Status configure(const MppiParams& params, const Model& model, const CameraIntrinsics<float>& cam_hat) {
    cam_hat_ = cam_hat;
    initialized_ = false;
    configured_ = false;
    if (!(cam_hat.fu > 0.0f) || !(cam_hat.fv > 0.0f)) return Status::kInvalidParameter;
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
  /// core's fallback on kDeadlineOverrun (core.hpp).
  template <class Executor>
  Status step(const FeatureFrame<float>& frame, Vec6<float>& v_c, Executor& executor,
              const Deadline& deadline = Deadline::none()) {
    v_c.setZero();
    if (!configured_) return Status::kInvalidParameter;
    if (!initialized_) return Status::kNotInitialized;
    const Status s = validate_frame(frame);
    if (s != Status::kOk) return s;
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

  /// For a model with a joint term (IbvsModel): the joints q [m, rad] read
  /// this period (the encoders), before step(). Computes the twist-to-joint-
  /// rate map q_dot = pinv(eJe(q)) eVc v_c there in double (the Cortex-M7's
  /// FPU has double) and hands q and the map, rounded to float, to the model.
  /// kOk and nothing done when the term is off or the model has none (so
  /// that one control loop serves every scheme). A non-finite q
  /// (kNonFiniteInput) or one more than kJointSlack beyond the term's bounds
  /// (kJointOutOfRange: an encoder error) leaves NaN joints in the model, so
  /// the next step() is refused (zero velocity) until a good reading comes.
  /// The discarded branch is not instantiated (the condition depends on
  /// Model), so the explicit instantiations for other models compile.
  Status observe_joints(const afma6::Joints<double>& q) {
    if constexpr (!detail::HasJointTerm<Model>::value) {
      static_cast<void>(q);
      return Status::kOk;
    } else {
      const Model& m = core_.model();
      if (!m.joint_limits) return Status::kOk;
      Status s = q.allFinite() ? Status::kOk : Status::kNonFiniteInput;
      for (int j = 0; j < 6 && s == Status::kOk; ++j)
        if (!(q(j) >= static_cast<double>(m.q_lo[j]) - kJointSlack &&
              q(j) <= static_cast<double>(m.q_hi[j]) + kJointSlack))
          s = Status::kJointOutOfRange;
      if (s != Status::kOk) {
        core_.set_model_joints(Vec6<float>::Constant(Model::kNoReading), Mat6<float>::Zero());
        return s;
      }
      core_.set_model_joints(q.cast<float>(), afma6::qdot_of_camera_twist<double>(q).cast<float>());
      return Status::kOk;
    }
  }
  /// How far beyond the joint term's bounds a reading may lie [m, rad]: the
  /// bounds are the limits less a margin, and a robot on its limit is inside.
  static constexpr double kJointSlack = 0.1;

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
