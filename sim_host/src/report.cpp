#include "mppi_vs/sim/report.hpp"

#include <cstdio>

namespace mppi_vs::sim {

namespace {
std::string num(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}
const char* flag(bool b) { return b ? "1" : "0"; }
}  // namespace

std::string summary_json(const TaskSpec& spec, const EpisodeResult& r) {
  std::string s = "{";
  s += "\"scheme\":\"" + std::string(scheme_name(spec.scheme)) + "\"";
  if (is_image_based(spec.scheme)) s += ",\"case\":" + std::to_string(static_cast<int>(spec.l_case));
  s += ",\"lambda\":" + num(effective_lambda(spec));
  if (is_mppi(spec.scheme)) {
    s += ",\"samples\":" + std::to_string(spec.mppi.samples) + ",\"horizon\":" + std::to_string(spec.mppi.horizon);
    s += ",\"threads\":" + std::to_string(spec.mppi.threads) + ",\"seed\":" + std::to_string(spec.mppi.seed);
  }
  s += ",\"converged\":" + std::string(r.converged ? "true" : "false");
  s += ",\"convergence_time_s\":" + (r.convergence_time_s ? num(*r.convergence_time_s) : std::string("null"));
  s += ",\"r_lm\":" + std::string(flag(r.r_lm)) + ",\"p_out\":" + flag(r.p_out) + ",\"r_jl\":" + flag(r.r_jl);
  s += ",\"joint_limit_stop_steps\":" + std::to_string(r.joint_limit_stop_steps);
  s += ",\"success\":" + std::string(r.success ? "true" : "false");
  s += ",\"final_translation_error_m\":" + num(r.final_translation_error_m);
  s += ",\"final_rotation_error_deg\":" + num(r.final_rotation_error_deg);
  s += ",\"final_feature_error\":" + num(r.final_feature_error);
  s += ",\"steps\":" + std::to_string(r.steps);
  s += ",\"commands_finite\":" + std::string(r.commands_finite ? "true" : "false");
  s += ",\"max_abs_v\":" + num(r.max_abs_v) + ",\"max_abs_w\":" + num(r.max_abs_w);
  s += ",\"faulted_steps\":" + std::to_string(r.faulted_steps);
  s += ",\"max_compute_ms\":" + num(r.max_compute_ms);
  s += ",\"duration_s\":" + num(spec.duration_s);
  s += "}";
  return s;
}

void write_trajectory_csv(std::ostream& os, const std::vector<TrajectorySample>& traj) {
  os << "t,q0,q1,q2,q3,q4,q5,vx,vy,vz,wx,wy,wz,tx,ty,tz,tux_deg,tuy_deg,tuz_deg";
  for (int i = 1; i <= kNumPoints; ++i) os << ",u" << i << ",v" << i;
  os << ",feature_error,status,joint_limit_stop,effective_samples,compute_ms\n";
  for (const TrajectorySample& s : traj) {
    const Vec3<double> tu = thetau_from_rotation(s.oMc.R);
    os << num(s.t);
    for (int j = 0; j < 6; ++j) os << ',' << num(s.q(j));
    for (int j = 0; j < 6; ++j) os << ',' << num(s.v_c(j));
    for (int j = 0; j < 3; ++j) os << ',' << num(s.oMc.t(j));
    for (int j = 0; j < 3; ++j) os << ',' << num(rad2deg(tu(j)));
    for (int i = 0; i < kNumPoints; ++i) os << ',' << num(s.uv[i](0)) << ',' << num(s.uv[i](1));
    os << ',' << num(s.feature_error) << ',' << to_string(s.status) << ',' << flag(s.joint_limit_stop) << ','
       << num(s.effective_samples) << ',' << num(s.compute_ms) << '\n';
  }
}

}  // namespace mppi_vs::sim
