// The classical visual-servoing laws of Section II: C-IBVS with the four
// interaction-matrix cases, C-3DVS and C-PBVS. Each takes a measured feature
// frame and returns the camera twist (v [m/s], w [rad/s], camera frame) and a
// status; on any status but kOk the twist is zero.
#pragma once

#include "mppi_vs/firmware/deadline.hpp"
#include "mppi_vs/firmware/depth_estimator.hpp"
#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/firmware/saturation.hpp"
#include "mppi_vs/model/afma6.hpp"
#include "mppi_vs/model/interaction.hpp"
#include "mppi_vs/model/pinv.hpp"

namespace mppi_vs {

template <class T>
struct ClassicalParams {
  T lambda = T(0.5);                                   ///< gain lambda_s [1/s]
  T dt = T(0.02);                                      ///< control period [s]
  T v_max = afma6::kMaxTranslationSpeed<T>;            ///< twist bounds applied by scaling [m/s]
  T w_max = afma6::kMaxRotationSpeed<T>;               ///< [rad/s]
  InteractionCase l_case = InteractionCase::kCurrent;  ///< IBVS only
  CameraIntrinsics<T> cam_hat;                         ///< the controller's estimate of the intrinsics (IBVS only)
  /// IBVS CASE #0 and #3: build L_hat with the frame's measured depths
  /// (frame.cP z, a depth sensor's, as ViSP's CURRENT law does in
  /// simulation) instead of the estimate propagated with the executed twist.
  bool measured_depth = false;
};

/// kOk if every gain, period, bound and focal length is finite and positive
/// and the principal point finite: an infinite gain or bound passed a bare
/// "> 0" test and turned the command into NaN (inf x 0 in the saturation).
template <class T>
inline Status validate_params(const ClassicalParams<T>& p) {
  const auto positive = [](T x) { return x > T(0) && dmath::is_finite(x); };  // false for NaN
  if (!positive(p.lambda) || !positive(p.dt) || !positive(p.v_max) || !positive(p.w_max))
    return Status::kInvalidParameter;
  if (!p.cam_hat.valid()) return Status::kInvalidParameter;
  if (static_cast<int>(p.l_case) > 3) return Status::kInvalidParameter;
  return Status::kOk;
}

/// Common shape of the three laws: reset() with the first frame, then step().
template <class T>
class ClassicalLawBase {
 public:
  /// kInvalidParameter for bad parameters or a target that is not finite
  /// with positive depths (validate_target).
  Status configure(const ClassicalParams<T>& params, const VisualTarget<T>& target) {
    params_ = params;
    target_ = target;
    configured_ = validate_params(params) == Status::kOk && validate_target(target) == Status::kOk;
    initialized_ = false;
    return configured_ ? Status::kOk : Status::kInvalidParameter;
  }
  const ClassicalParams<T>& params() const { return params_; }

  /// Starts servoing from the first frame (all points visible).
  Status reset(const FeatureFrame<T>& first) {
    const Status s = validate_frame(first);
    if (s != Status::kOk) return s;
    initialized_ = configured_;
    return configured_ ? Status::kOk : Status::kInvalidParameter;
  }
  /// The twist the robot executed over the last period (odometry); only the
  /// laws with an internal model use it.
  void observe_applied_twist(const Vec6<T>&) {}

 protected:
  // Checks the frame and the state; on failure zeroes v_c.
  Status check(const FeatureFrame<T>& frame, Vec6<T>& v_c) const {
    v_c.setZero();
    if (!configured_) return Status::kInvalidParameter;
    if (!initialized_) return Status::kNotInitialized;
    return validate_frame(frame);
  }
  // v_c = -lambda pinv(L) e, then the bounds; zero if L lost rank.
  template <int N>
  Status pinv_law(const Mat<T, N, 6>& L, const Vec<T, N>& e, Vec6<T>& v_c) const {
    Mat<T, 6, N> L_pinv;
    if (pseudo_inverse(L, L_pinv).rank < 6) {
      v_c.setZero();
      return Status::kSingular;
    }
    v_c = saturate_twist_scaled<T>(-params_.lambda * (L_pinv * e), params_.v_max, params_.w_max);
    return Status::kOk;
  }

  ClassicalParams<T> params_;
  VisualTarget<T> target_;
  bool configured_ = false;
  bool initialized_ = false;
};

/// C-IBVS (eq. 6): v_c = -lambda pinv(L_hat) (s - s*), s in pixels.
template <class T>
class ClassicalIbvs : public ClassicalLawBase<T> {
 public:
  /// Starts servoing; the depths known at start come from first.cP.
  Status reset(const FeatureFrame<T>& first) {
    const Status s = ClassicalLawBase<T>::reset(first);
    if (s == Status::kOk) {
      depth_.reset(first.cP);
      last_uv_ = first.uv;
    }
    return s;
  }

  /// Propagates the depth estimate (CASE #0, #3) with the executed twist, so
  /// that a robot stopped on a joint limit does not drift the estimate.
  void observe_applied_twist(const Vec6<T>& v_applied) {
    if (this->initialized_) depth_.propagate(v_applied, last_uv_, this->params_.cam_hat, this->params_.dt);
  }

  /// A few microseconds: the deadline is not polled. kInvalidDepth (zero
  /// twist) if CASE #0 or #3 would use a depth estimate that is not finite
  /// and positive (a drift, or a non-finite applied twist): the control loop
  /// then restarts the law from the next good frame.
  Status step(const FeatureFrame<T>& frame, Vec6<T>& v_c, const Deadline&) { return step(frame, v_c); }
  Status step(const FeatureFrame<T>& frame, Vec6<T>& v_c) {
    const Status s = this->check(frame, v_c);
    if (s != Status::kOk) return s;
    const ClassicalParams<T>& p = this->params_;
    const bool uses_estimate =
        !p.measured_depth && (p.l_case == InteractionCase::kCurrent || p.l_case == InteractionCase::kMean);
    if (uses_estimate && !depth_.valid()) return Status::kInvalidDepth;
    std::array<T, kNumPoints> Z_star, Z = depth_.Z;
    for (int i = 0; i < kNumPoints; ++i) {
      Z_star[i] = this->target_.cP[i](2);
      if (p.measured_depth) Z[i] = frame.cP[i](2);
    }
    // Every case, no default: a new one is a -Wswitch error until handled
    // (validate_params refuses a value out of range; L is then zero).
    Mat<T, 2 * kNumPoints, 6> L = Mat<T, 2 * kNumPoints, 6>::Zero();
    switch (p.l_case) {
      case InteractionCase::kCurrent: L = stacked_interaction_pixel(frame.uv, Z, p.cam_hat); break;
      case InteractionCase::kCurrentDesiredDepth: L = stacked_interaction_pixel(frame.uv, Z_star, p.cam_hat); break;
      case InteractionCase::kDesired: L = stacked_interaction_pixel(this->target_.uv, Z_star, p.cam_hat); break;
      case InteractionCase::kMean:
        L = T(0.5) * (stacked_interaction_pixel(frame.uv, Z, p.cam_hat) +
                      stacked_interaction_pixel(this->target_.uv, Z_star, p.cam_hat));
        break;
    }
    Vec<T, 2 * kNumPoints> e;
    for (int i = 0; i < kNumPoints; ++i) e.template segment<2>(2 * i) = frame.uv[i] - this->target_.uv[i];
    last_uv_ = frame.uv;
    return this->pinv_law(L, e, v_c);
  }

  const DepthEstimator<T>& depth() const { return depth_; }

 private:
  DepthEstimator<T> depth_;
  std::array<Vec2<T>, kNumPoints> last_uv_{};
};

/// C-3DVS (eq. 7): the same law on the 3D points in the camera frame.
template <class T>
class Classical3dvs : public ClassicalLawBase<T> {
 public:
  /// A few microseconds: the deadline is not polled.
  Status step(const FeatureFrame<T>& frame, Vec6<T>& v_c, const Deadline&) { return step(frame, v_c); }
  Status step(const FeatureFrame<T>& frame, Vec6<T>& v_c) {
    const Status s = this->check(frame, v_c);
    if (s != Status::kOk) return s;
    Mat<T, 3 * kNumPoints, 6> L;
    Vec<T, 3 * kNumPoints> e;
    for (int i = 0; i < kNumPoints; ++i) {
      L.template middleRows<3>(3 * i) = interaction_point_3d(frame.cP[i]);
      e.template segment<3>(3 * i) = frame.cP[i] - this->target_.cP[i];
    }
    return this->pinv_law(L, e, v_c);
  }
};

/// C-PBVS (eq. 10): v = -lambda c*R_c^T c*t_c, w = -lambda theta-u.
template <class T>
class ClassicalPbvs : public ClassicalLawBase<T> {
 public:
  /// A few microseconds: the deadline is not polled.
  Status step(const FeatureFrame<T>& frame, Vec6<T>& v_c, const Deadline&) { return step(frame, v_c); }
  Status step(const FeatureFrame<T>& frame, Vec6<T>& v_c) {
    const Status s = this->check(frame, v_c);
    if (s != Status::kOk) return s;
    const Pose<T> cdMc = this->target_.cdMo * frame.cMo.inverse();
    Vec6<T> v;
    v.template head<3>() = -this->params_.lambda * (cdMc.R.transpose() * cdMc.t);
    v.template tail<3>() = -this->params_.lambda * thetau_from_rotation(cdMc.R);
    v_c = saturate_twist_scaled<T>(v, this->params_.v_max, this->params_.w_max);
    return Status::kOk;
  }
};

}  // namespace mppi_vs
