#include "mppi_vs/sim/report.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "mppi_vs/sim/text_numbers.hpp"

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

nlohmann::json feature_path_json(const FeaturePathCounts& c) {
  nlohmann::json j;
  j["faulted_by_status"] = c.faulted_by_status;
  j["late_frames"] = c.late_frames;
  j["bridged_periods"] = c.bridged_periods;
  j["predicted_points"] = c.predicted_points;
  j["gated_points"] = c.gated_points;
  j["zero_commands_bridged"] = c.zero_commands_bridged;
  j["max_dv"] = to_9_digits(c.max_dv);
  j["max_dw"] = to_9_digits(c.max_dw);
  return j;
}

bool parse_feature_path(const nlohmann::json& j, FeaturePathCounts& c) {
  c = FeaturePathCounts{};
  if (!j.is_object()) return false;
  const auto by = j.find("faulted_by_status");
  if (by == j.end() || !by->is_object()) return false;
  for (auto it = by->begin(); it != by->end(); ++it) {
    if (!it->is_number_integer()) return false;
    c.faulted_by_status[it.key()] = it->get<int>();
  }
  const auto get = [&j](const char* key, auto& out) {
    const auto f = j.find(key);
    if (f == j.end() || !f->is_number()) return false;
    out = f->get<std::remove_reference_t<decltype(out)>>();
    return true;
  };
  return get("late_frames", c.late_frames) && get("bridged_periods", c.bridged_periods) &&
         get("predicted_points", c.predicted_points) && get("gated_points", c.gated_points) &&
         get("zero_commands_bridged", c.zero_commands_bridged) && get("max_dv", c.max_dv) && get("max_dw", c.max_dw);
}

std::string summary_json(const TaskSpec& spec, const EpisodeResult& r) {
  nlohmann::ordered_json j;  // the fields in this order
  j["scheme"] = scheme_name(spec.scheme);
  if (is_image_based(spec.scheme)) j["case"] = static_cast<int>(spec.l_case);
  j["lambda"] = to_9_digits(effective_lambda(spec));
  if (is_mppi(spec.scheme)) {
    // lambda sets the control cost R; the weights' temperature is lambda
    // itself, or chosen each period for the ESS target (--ess-target).
    nlohmann::ordered_json t;
    t["adaptive"] = spec.mppi.ess_fraction > 0.0;
    if (r.temperature) {
      t["min"] = to_9_digits(r.temperature->min);
      t["median"] = to_9_digits(r.temperature->median);
      t["max"] = to_9_digits(r.temperature->max);
    }
    j["temperature"] = t;
    j["samples"] = spec.mppi.samples;
    j["horizon"] = spec.mppi.horizon;
    j["threads"] = spec.mppi.threads;
    j["seed"] = spec.mppi.seed;
  }
  j["converged"] = r.converged;
  j["convergence_time_s"] = r.convergence_time_s ? nlohmann::ordered_json(to_9_digits(*r.convergence_time_s)) : nullptr;
  j["r_lm"] = r.r_lm ? 1 : 0;  // 0/1 flags, as in the paper's table
  j["p_out"] = r.p_out ? 1 : 0;
  j["points_out"] = r.points_out;  // how many points left the image
  j["r_jl"] = r.r_jl ? 1 : 0;
  j["joint_limit_stop_steps"] = r.joint_limit_stop_steps;
  j["success"] = r.success;
  j["final_translation_error_m"] = to_9_digits(r.final_translation_error_m);
  j["final_rotation_error_deg"] = to_9_digits(r.final_rotation_error_deg);
  j["final_feature_error"] = to_9_digits(r.final_feature_error);
  j["steps"] = r.steps;
  j["commands_finite"] = r.commands_finite;
  j["max_abs_v"] = to_9_digits(r.max_abs_v);
  j["max_abs_w"] = to_9_digits(r.max_abs_w);
  j["faulted_steps"] = r.faulted_steps;
  j["feature_path"] = feature_path_json(r.feature_path);
  j["max_compute_ms"] = to_9_digits(r.max_compute_ms);
  j["duration_s"] = to_9_digits(spec.duration_s);
  if (r.board) {
    const EpisodeResult::BoardTiming& b = *r.board;
    j["board"] = {{"image", spec.board_image},
                  {"steps", b.steps},
                  {"compute_mean_ms", to_9_digits(b.mean_ms)},
                  {"compute_p99_ms", to_9_digits(b.p99_ms)},
                  {"compute_max_ms", to_9_digits(b.max_ms)},
                  {"overruns", b.overruns}};
    if (b.link)
      j["board"]["link_faults"] = {{"rate", to_9_digits(spec.board_link_fault_rate)},
                                   {"features_lost", b.link->features_lost},
                                   {"answers_lost", b.link->answers_lost},
                                   {"requests_lost", b.link->requests_lost},
                                   {"commands_lost", b.link->commands_lost},
                                   {"reports_lost", b.link->reports_lost},
                                   {"status_mismatches", b.link->status_mismatches}};
  }
  return j.dump();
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
