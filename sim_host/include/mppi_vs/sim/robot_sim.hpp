// The simulated Afma6 gantry, as ViSP's realistic simulator behaves
// (docs/afma6.md): camera twist to joint rates through
// pinv(eJe) eVc, twist and joint-rate saturation, explicit Euler in joint
// space, and the joint-limit stop. Double precision: this is the world.
#pragma once

#include <limits>

#include "mppi_vs/model/afma6.hpp"

namespace mppi_vs::sim {

struct RobotSimParams {
  double v_max = afma6::kMaxTranslationSpeed<double>;  ///< twist saturation, translation [m/s]
  double w_max = afma6::kMaxRotationSpeed<double>;     ///< twist saturation, rotation [rad/s]
  double qdot_max = afma6::kMaxJointRate<double>;      ///< joint-rate saturation [m/s or rad/s]
  afma6::JointLimits<double> limits = afma6::JointLimits<double>::legacy();
  /// The joint controllers' response (--actuator-lag, --accel-max): the
  /// executed camera twist follows the saturated command with a first-order
  /// lag of time constant lag_s [s] (0: at once), its change per period
  /// bounded by accel_v [m/s^2] and accel_w [rad/s^2] (infinity: no bound).
  double lag_s = 0.0;
  double accel_v = std::numeric_limits<double>::infinity();
  double accel_w = std::numeric_limits<double>::infinity();
};

/// What happened during one step.
struct RobotStepReport {
  bool joint_limit_stop = false;  ///< a joint sat on its limit, pushed outward: all joints stopped
  bool hit_limit = false;         ///< the step was shortened to land on a limit
  int limit_joint = -1;           ///< which joint (0..5), if any
};

class RobotSim {
 public:
  explicit RobotSim(const RobotSimParams& params = {}) : params_(params) {}

  /// Places the robot so that the camera is at oMc (object frame). Returns
  /// false if no inverse-kinematics solution lies inside the joint limits.
  bool set_camera_pose(const Pose<double>& oMc);
  void set_joints(const afma6::Joints<double>& q) { q_ = q; }

  /// Applies the camera twist v_c (camera frame, m/s and rad/s) for dt [s].
  RobotStepReport step(const Vec6<double>& v_c, double dt);

  const afma6::Joints<double>& joints() const { return q_; }
  const afma6::Joints<double>& joint_rates() const { return qdot_; }
  /// The camera twist (camera frame) the robot actually executed during the
  /// last step: zero after a joint-limit stop, shortened on landing on a limit.
  const Vec6<double>& applied_camera_twist() const { return v_applied_; }
  /// Camera pose in the object frame.
  Pose<double> camera_pose() const;
  const RobotSimParams& params() const { return params_; }

  /// Joint rates for a camera twist, after both saturations.
  afma6::Joints<double> joint_rates_for(const Vec6<double>& v_c) const;

 private:
  // The twist the joint controllers track this period: the saturated command
  // through the lag and the acceleration bound.
  Vec6<double> tracked_twist(const Vec6<double>& v_c, double dt);
  Vec6<double> v_tracked_ = Vec6<double>::Zero();
  RobotSimParams params_;
  afma6::Joints<double> q_ = afma6::Joints<double>::Zero();
  afma6::Joints<double> qdot_ = afma6::Joints<double>::Zero();
  Vec6<double> v_applied_ = Vec6<double>::Zero();
  int joint_on_limit_ = -1;  // joint that landed on a limit, -1 if none
};

}  // namespace mppi_vs::sim
