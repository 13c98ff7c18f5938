#include "mppi_vs/sim/robot_sim.hpp"

#include <cmath>

#include "mppi_vs/firmware/saturation.hpp"
#include "mppi_vs/model/pinv.hpp"

namespace mppi_vs::sim {

bool RobotSim::set_camera_pose(const Pose<double>& oMc) {
  const Pose<double> f_M_e = afma6::fMo<double>() * oMc * afma6::eMc<double>().inverse();
  const auto ik = afma6::inverse_kinematics<double>(f_M_e, afma6::Joints<double>::Zero(), params_.limits);
  if (!ik.ok) return false;
  q_ = ik.q;
  qdot_.setZero();
  v_tracked_.setZero();
  joint_on_limit_ = -1;
  return true;
}

Pose<double> RobotSim::camera_pose() const { return afma6::fMo<double>().inverse() * afma6::fMc<double>(q_); }

afma6::Joints<double> RobotSim::joint_rates_for(const Vec6<double>& v_c) const {
  const Vec6<double> v = saturate_twist_scaled<double>(v_c, params_.v_max, params_.w_max);
  Mat6<double> J_pinv;
  // Near the wrist singularity pinv() drops the lost direction (ViSP zeroes
  // the corresponding entries of the inverse).
  pseudo_inverse<double, 6, 6>(afma6::eJe<double>(q_), J_pinv, 1e-6);
  afma6::Joints<double> qdot = J_pinv * (afma6::eVc<double>(afma6::eMc<double>()) * v);
  double scale = 1.0;
  for (int j = 0; j < 6; ++j) {
    const double a = std::fabs(qdot(j));
    if (a > params_.qdot_max) scale = std::fmin(scale, params_.qdot_max / a);
  }
  return qdot * scale;
}

Vec6<double> RobotSim::tracked_twist(const Vec6<double>& v_c, double dt) {
  const bool lag = params_.lag_s > 0.0;
  const bool bounded = std::isfinite(params_.accel_v) || std::isfinite(params_.accel_w);
  if (!lag && !bounded) return v_c;  // the ideal robot: joint_rates_for saturates it, as before
  const Vec6<double> v = saturate_twist_scaled<double>(v_c, params_.v_max, params_.w_max);
  Vec6<double> d = v - v_tracked_;
  if (lag) d *= 1.0 - std::exp(-dt / params_.lag_s);
  for (int j = 0; j < 6; ++j) {
    const double a = (j < 3 ? params_.accel_v : params_.accel_w) * dt;
    d(j) = std::fmin(std::fmax(d(j), -a), a);
  }
  return v_tracked_ += d;
}

RobotStepReport RobotSim::step(const Vec6<double>& v_c, double dt) {
  RobotStepReport report;
  qdot_ = joint_rates_for(tracked_twist(v_c, dt));
  v_applied_.setZero();
  const auto& lim = params_.limits;
  if (joint_on_limit_ >= 0) {
    const int j = joint_on_limit_;
    const bool at_min = q_(j) <= lim.q_min(j);
    const bool outward = at_min ? qdot_(j) < 0.0 : qdot_(j) > 0.0;
    if (outward) {  // the Afma6 controller stops every joint
      qdot_.setZero();
      v_tracked_.setZero();
      report.joint_limit_stop = true;
      report.limit_joint = j;
      return report;
    }
    joint_on_limit_ = -1;
  }
  // Shorten the whole step so that the first joint to cross lands on its limit.
  double fraction = 1.0;
  int first = -1;
  for (int j = 0; j < 6; ++j) {
    const double q_next = q_(j) + qdot_(j) * dt;
    double f = 1.0;
    if (q_next > lim.q_max(j)) f = (lim.q_max(j) - q_(j)) / (qdot_(j) * dt);
    if (q_next < lim.q_min(j)) f = (lim.q_min(j) - q_(j)) / (qdot_(j) * dt);
    if (f < fraction) {
      fraction = std::fmax(f, 0.0);
      first = j;
    }
  }
  // Executed twist in the camera frame: cVe eJe q_dot, over the whole period.
  const Pose<double> cMe = afma6::eMc<double>().inverse();
  v_applied_ = afma6::eVc<double>(cMe) * (afma6::eJe<double>(q_) * (qdot_ * fraction));
  q_ += qdot_ * (dt * fraction);
  if (first >= 0) {
    q_(first) = qdot_(first) > 0.0 ? lim.q_max(first) : lim.q_min(first);
    joint_on_limit_ = first;
    report.hit_limit = true;
    report.limit_joint = first;
  }
  return report;
}

}  // namespace mppi_vs::sim
