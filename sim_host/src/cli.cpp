#include "mppi_vs/sim/cli.hpp"

#include <initializer_list>
#include <limits>
#include <optional>

#include "mppi_vs/sim/controllers.hpp"
#include "mppi_vs/sim/flag_parser.hpp"
#include "mppi_vs/sim/text_numbers.hpp"

namespace mppi_vs::sim {

namespace {

using V = FlagValues;

// n numbers; false if there are fewer or more, or one is not a number.
bool numbers(const V& v, std::size_t n, double* out) {
  if (v.size() != n) return false;
  for (std::size_t k = 0; k < n; ++k)
    if (!parse_double(v[k], out[k])) return false;
  return true;
}
bool number(const V& v, double& out) { return numbers(v, 1, &out); }
bool positive(const V& v, double& out) { return number(v, out) && out > 0.0; }
bool integer(const V& v, long lo, long hi, long& out) { return v.size() == 1 && parse_integer(v[0], lo, hi, out); }
bool share(const V& v, double& out, bool one_included) {
  return number(v, out) && out >= 0.0 && (one_included ? out <= 1.0 : out < 1.0);
}

// One of a few named values: sets out, or returns err.
template <class E>
std::string choose(const V& v, std::initializer_list<std::pair<const char*, E>> names, E& out, const char* err) {
  for (const auto& n : names)
    if (v.size() == 1 && v[0] == n.first) {
      out = n.second;
      return "";
    }
  return err;
}

// A handler's answer: "" when its check holds, else its message.
std::string set_if(bool ok, const char* err) { return ok ? "" : err; }

std::string pose_flag(const V& v, Pose<double>& pose, const char* flag) {
  double p[6];
  if (!numbers(v, 6, p)) return std::string(flag) + " expects 6 numbers: tx ty tz [m] tux tuy tuz [deg]";
  pose = pose_from_paper(p[0], p[1], p[2], p[3], p[4], p[5]);
  return "";
}

void add_task_flags(FlagParser& p, CliOptions& o) {
  p.add_valued("--scheme", 1, [&o](const V& v) -> std::string {
    const auto s = v.size() == 1 ? parse_scheme(v[0]) : std::nullopt;
    if (!s) return "--scheme expects c-ibvs, c-3dvs, c-pbvs, mppi-ibvs, mppi-3dvs or mppi-pbvs";
    o.spec.scheme = *s;
    o.have_scheme = true;
    return "";
  });
  p.add_valued("--init", 6, [&o](const V& v) {
    o.have_init = true;
    return pose_flag(v, o.spec.oMc_init, "--init");
  });
  p.add_valued("--desired", 6, [&o](const V& v) {
    if (v.size() == 1 && v[0] == "pc2") return o.spec.oMc_desired = paper_desired_pose_2<double>(), std::string();
    return pose_flag(v, o.spec.oMc_desired, "--desired");
  });
  p.add_valued("--case", 1, [&o](const V& v) {
    long n = 0;
    const bool ok = integer(v, 0, 3, n);
    if (ok) o.spec.l_case = static_cast<InteractionCase>(n);
    return set_if(ok, "--case expects 0, 1, 2 or 3");
  });
  p.add_valued("--depth", 1, [&o](const V& v) {
    const bool ok = v.size() == 1 && (v[0] == "estimated" || v[0] == "true");
    if (ok) o.spec.measured_depth = v[0] == "true";
    return set_if(ok, "--depth expects estimated or true");
  });
  p.add_valued("--lambda", 1, [&o](const V& v) {
    double x = 0.0;
    const bool ok = positive(v, x);
    if (ok) o.spec.lambda = x;
    return set_if(ok, "--lambda expects a number > 0");
  });
  p.add_valued("--duration", 1, [&o](const V& v) {
    double x = 0.0;
    const bool ok = positive(v, x) && x <= 1e5;
    if (ok) o.spec.duration_s = x;
    return set_if(ok, "--duration expects seconds in (0, 1e5]");
  });
  p.add_switch("--noise", [&o] { o.spec.noise = SensorNoise{1.0, 0.005}; });
  p.add_valued("--depth-offset", 1, [&o](const V& v) {
    double x = 0.0;
    const bool ok = number(v, x) && x > -1.0 && x <= 10.0;
    if (ok) o.spec.depth_scale = 1.0 + x;
    return set_if(ok, "--depth-offset expects a relative offset in (-1, 10], e.g. -0.5 or 2");
  });
  p.add_valued("--out-of-image", 1, [&o](const V& v) {
    const bool ok = v.size() == 1 && (v[0] == "stop" || v[0] == "continue");
    if (ok) o.spec.stop_on_point_out = v[0] == "stop";
    return set_if(ok, "--out-of-image expects stop or continue");
  });
  p.add_valued("--calib", 5, [&o](const V& v) -> std::string {
    double e[5];
    if (!numbers(v, 5, e)) return "--calib expects 5 numbers";
    for (double x : e)
      if (!(x > -1.0)) return "--calib errors must be > -1 (relative)";
    o.spec.calibration = CalibrationError{e[0], e[1], e[2], e[3], e[4]};
    return "";
  });
  p.add_valued("--seed", 1, [&o](const V& v) {
    long n = 0;
    const bool ok = integer(v, 0, std::numeric_limits<long>::max(), n);
    if (ok) o.spec.seed = o.spec.mppi.seed = static_cast<std::uint64_t>(n);
    return set_if(ok, "--seed expects a non-negative integer");
  });
  p.add_valued("--joint-limits", 1, [&o](const V& v) {
    return choose<afma6::JointLimits<double>>(
        v, {{"legacy", afma6::JointLimits<double>::legacy()}, {"visp37", afma6::JointLimits<double>::visp37()}},
        o.spec.robot.limits, "--joint-limits expects legacy or visp37");
  });
}

void add_sampling_flags(FlagParser& p, CliOptions& o) {
  p.add_valued("--samples", 1, [&o](const V& v) {
    long n = 0;
    const bool ok = integer(v, 1, 1L << 30, n);
    if (ok) o.spec.mppi.samples = static_cast<int>(n);
    return set_if(ok, "--samples expects a positive integer");
  });
  p.add_valued("--horizon", 1, [&o](const V& v) {
    long n = 0;
    const bool ok = integer(v, 1, 1L << 30, n);
    if (ok) o.spec.mppi.horizon = static_cast<int>(n);
    return set_if(ok, "--horizon expects a positive integer");
  });
  p.add_valued("--sigma", 6, [&o](const V& v) {
    Vec6<double> s;
    bool ok = numbers(v, 6, s.data());
    for (int i = 0; ok && i < 6; ++i) ok = s(i) > 0.0 && s(i) <= 100.0;
    if (ok) o.spec.mppi.sigma_u = s;
    return set_if(ok, "--sigma expects 6 numbers in (0, 100]");
  });
  p.add_valued("--sigma-reading", 1, [&o](const V& v) {
    return choose<mppi::SigmaReading>(v,
                                      {{"std-cost", mppi::SigmaReading::kStdDevAndCost},
                                       {"std", mppi::SigmaReading::kStdDev},
                                       {"variance", mppi::SigmaReading::kVariance}},
                                      o.spec.mppi.sigma_reading, "--sigma-reading expects std-cost, std or variance");
  });
  p.add_valued("--weighting", 1, [&o](const V& v) {
    return choose<mppi::Weighting>(
        v, {{"whole", mppi::Weighting::kWholeTrajectory}, {"cost-to-go", mppi::Weighting::kCostToGo}},
        o.spec.mppi.weighting, "--weighting expects whole or cost-to-go");
  });
  p.add_valued("--smoothing", 1, [&o](const V& v) {
    return choose<mppi::Smoothing>(v, {{"none", mppi::Smoothing::kNone}, {"savgol", mppi::Smoothing::kSavitzkyGolay9}},
                                   o.spec.mppi.smoothing, "--smoothing expects none or savgol");
  });
  p.add_valued("--threads", 1, [&o](const V& v) {
    long n = 0;
    const bool ok = integer(v, 1, 4, n);
    if (ok) o.spec.mppi.threads = static_cast<int>(n);
    return set_if(ok, "--threads expects 1, 2, 3 or 4");
  });
  // Applied before every other flag (profile_of), so here it only takes its value.
  p.add_valued("--profile", 1, [](const V&) { return std::string(); });
}

// The options of the default profile beyond the paper; each switch on and off.
void add_profile_option_flags(FlagParser& p, CliOptions& o) {
  const std::pair<const char*, bool MppiSpec::*> switches[] = {{"keep-nominal", &MppiSpec::keep_nominal_sample},
                                                               {"joint-limit-term", &MppiSpec::joint_limit_term},
                                                               {"antithetic", &MppiSpec::antithetic},
                                                               {"image-term", &MppiSpec::image_term}};
  for (const auto& [name, member] : switches) {
    p.add_switch(std::string("--") + name, [&o, m = member] { o.spec.mppi.*m = true; });
    p.add_switch(std::string("--no-") + name, [&o, m = member] { o.spec.mppi.*m = false; });
  }
  p.add_valued("--ess-target", 1, [&o](const V& v) {
    return set_if(share(v, o.spec.mppi.ess_fraction, true), "--ess-target expects a share in [0, 1] (0: off)");
  });
  p.add_valued("--lambda-range", 2, [&o](const V& v) {
    double r[2];
    const bool ok = numbers(v, 2, r) && r[0] > 0.0 && r[1] >= r[0] && r[1] <= 1e30;
    if (ok) o.spec.mppi.lambda_min = r[0], o.spec.mppi.lambda_max = r[1];
    return set_if(ok, "--lambda-range expects 0 < LO <= HI");
  });
  p.add_valued("--ancillary", 1, [&o](const V& v) {
    return set_if(share(v, o.spec.mppi.ancillary_fraction, false), "--ancillary expects a share in [0, 1)");
  });
  p.add_valued("--brake", 1, [&o](const V& v) {
    return set_if(share(v, o.spec.mppi.brake_fraction, false), "--brake expects a share in [0, 1)");
  });
  p.add_valued("--ancillary-gain", 1, [&o](const V& v) {
    double x = 0.0;
    const bool ok = positive(v, x) && x <= 100.0;
    if (ok) o.spec.mppi.ancillary_gain = x;
    return set_if(ok, "--ancillary-gain expects a gain in (0, 100] [1/s]");
  });
}

void add_fault_flags(FlagParser& p, CliOptions& o) {
  p.add_valued("--drop-rate", 1, [&o](const V& v) {
    return set_if(share(v, o.spec.faults.drop_rate, false), "--drop-rate expects a probability in [0, 1)");
  });
  p.add_valued("--latency", 1, [&o](const V& v) {
    long n = 0;
    const bool ok = integer(v, 0, 50, n);
    if (ok) o.spec.faults.latency_frames = static_cast<int>(n);
    return set_if(ok, "--latency expects 0..50 periods");
  });
  p.add_valued("--noise-burst", 3, [&o](const V& v) {
    double b[3];
    const bool ok = numbers(v, 3, b) && b[0] >= 0.0 && b[1] >= 0.0 && b[2] >= 0.0;
    if (ok) o.spec.faults.burst_start_s = b[0], o.spec.faults.burst_duration_s = b[1], o.spec.faults.burst_px = b[2];
    return set_if(ok, "--noise-burst expects START DURATION [s] PX, all >= 0");
  });
  p.add_valued("--occlude", 3, [&o](const V& v) {
    // POINTS: one digit per point, 1..4, e.g. 1 or 12.
    unsigned mask = 0;
    bool ok = v.size() == 3 && !v[0].empty() && v[0].size() <= 4;
    for (std::size_t k = 0; ok && k < v[0].size(); ++k) {
      ok = v[0][k] >= '1' && v[0][k] <= '4';
      if (ok) mask |= 1u << static_cast<unsigned>(v[0][k] - '1');
    }
    double b[2];
    ok = ok && parse_double(v[1], b[0]) && parse_double(v[2], b[1]) && b[0] >= 0.0 && b[1] >= 0.0;
    if (ok) o.spec.faults.occluded_mask = mask, o.spec.faults.occlusion_start_s = b[0];
    if (ok) o.spec.faults.occlusion_duration_s = b[1];
    return set_if(ok, "--occlude expects POINTS (digits 1..4, e.g. 1 or 12) START DURATION [s]");
  });
  p.add_switch("--no-prediction", [&o] { o.spec.prediction.enabled = false; });
  p.add_valued("--prediction-bounds", 2, [&o](const V& v) {
    double b[2];
    const bool ok = numbers(v, 2, b) && b[0] >= 0.0 && b[0] <= 1.0 && b[1] >= 0.0 && b[1] <= 10.0;
    if (ok) o.spec.prediction.max_bridge_s = static_cast<float>(b[0]);
    if (ok) o.spec.prediction.max_hidden_s = static_cast<float>(b[1]);
    return set_if(ok, "--prediction-bounds expects BRIDGE [0, 1] HIDDEN [0, 10] [s]");
  });
  p.add_valued("--gate", 1, [&o](const V& v) {
    double x = 0.0;
    const bool ok = number(v, x) && x >= 0.0 && x <= 1e4;
    if (ok) o.spec.prediction.gate_px = static_cast<float>(x);
    return set_if(ok, "--gate expects a radius in [0, 1e4] px (0: no gate)");
  });
  p.add_valued("--max-frame-age", 1, [&o](const V& v) {
    double x = 0.0;
    const bool ok = number(v, x) && x >= 0.0 && x <= 0.3;
    if (ok) o.spec.max_frame_age_s = x;
    return set_if(ok, "--max-frame-age expects [0, 0.3] s (0: no bound)");
  });
  p.add_valued("--actuator-lag", 1, [&o](const V& v) {
    double x = 0.0;
    const bool ok = number(v, x) && x >= 0.0 && x <= 1.0;
    if (ok) o.spec.robot.lag_s = x;
    return set_if(ok, "--actuator-lag expects a time constant in [0, 1] s (0: none)");
  });
  p.add_valued("--model-lag", 1, [&o](const V& v) {
    double x = 0.0;
    const bool ok = number(v, x) && x >= 0.0 && x <= 1.0;
    if (ok) o.spec.mppi.model_lag_s = x;
    return set_if(ok, "--model-lag expects a time constant in [0, 1] s (0: none)");
  });
  p.add_valued("--model-accel", 2, [&o](const V& v) {
    double b[2];
    const bool ok = numbers(v, 2, b) && b[0] > 0.0 && b[1] > 0.0;
    if (ok) o.spec.mppi.model_accel_v = b[0], o.spec.mppi.model_accel_w = b[1];
    return set_if(ok, "--model-accel expects A [m/s^2] W [rad/s^2], both > 0");
  });
  p.add_valued("--accel-max", 2, [&o](const V& v) {
    double b[2];
    const bool ok = numbers(v, 2, b) && b[0] > 0.0 && b[1] > 0.0;
    if (ok) o.spec.robot.accel_v = b[0], o.spec.robot.accel_w = b[1];
    return set_if(ok, "--accel-max expects A [m/s^2] W [rad/s^2], both > 0");
  });
}

void add_constraint_and_output_flags(FlagParser& p, CliOptions& o) {
  p.add_valued("--vmax", 1,
               [&o](const V& v) { return set_if(positive(v, o.spec.mppi.v_max), "--vmax expects a number > 0"); });
  p.add_valued("--wmax", 1,
               [&o](const V& v) { return set_if(positive(v, o.spec.mppi.w_max), "--wmax expects a number > 0"); });
  p.add_valued("--zmax", 1,
               [&o](const V& v) { return set_if(positive(v, o.spec.mppi.z_max), "--zmax expects a depth > 0 [m]"); });
  p.add_valued("--w1", 1, [&o](const V& v) {
    double x = 0.0;
    const bool ok = positive(v, x) && x <= 1e6;
    if (ok) o.spec.mppi.pbvs_w1 = x;
    return set_if(ok, "--w1 expects a weight in (0, 1e6]");
  });
  p.add_valued("--w2", 1, [&o](const V& v) {
    double x = 0.0;
    const bool ok = positive(v, x) && x <= 1e6;
    if (ok) o.spec.mppi.pbvs_w2 = x;
    return set_if(ok, "--w2 expects a weight in (0, 1e6]");
  });
  p.add_valued("--visibility", 1, [&o](const V& v) {
    return choose<mppi::PbvsVisibility>(v,
                                        {{"none", mppi::PbvsVisibility::kNone},
                                         {"eq17", mppi::PbvsVisibility::kEq17},
                                         {"eq18", mppi::PbvsVisibility::kEq18}},
                                        o.spec.mppi.visibility, "--visibility expects none, eq17 or eq18");
  });
  p.add_valued("--trajectory", 1, [&o](const V& v) {
    const bool ok = v.size() == 1 && !v[0].empty();
    if (ok) o.trajectory_path = v[0];
    return set_if(ok, "--trajectory expects a file name");
  });
  p.add_valued("--summary-json", 1, [&o](const V& v) {
    const bool ok = v.size() == 1 && !v[0].empty();
    if (ok) o.summary_path = v[0];
    return set_if(ok, "--summary-json expects a file name or -");
  });
}

void add_board_flags(FlagParser& p, CliOptions& o) {
  p.add_valued("--board", 1, [&o](const V& v) {
    const bool ok = v.size() == 1 && !v[0].empty();
    if (ok) o.spec.board_image = v[0];
    return set_if(ok, "--board expects a firmware image (.elf)");
  });
  p.add_valued("--link-faults", 1, [&o](const V& v) {
    double x = 0.0;
    const bool ok = v.size() == 1 && parse_double(v[0], x) && x >= 0.0 && x <= 0.5;
    if (ok) o.spec.board_link_fault_rate = x;
    return set_if(ok, "--link-faults expects a share of frames in [0, 0.5]");
  });
  p.add_valued("--compare-host", 0, [&o](const V&) {
    o.compare_host = true;
    return std::string();
  });
}

// --profile's value, wherever it stands (the last one wins), so that the
// profile can be applied before every other flag overrides it.
std::optional<std::string> profile_of(const V& args) {
  std::optional<std::string> name;
  FlagParser p;
  p.add_valued("--profile", 1, [&name](const V& v) { return name = v.empty() ? "" : v[0], std::string(); });
  std::string ignored;  // only --profile is known here: the others are the second pass's
  p.parse(args, ignored);
  return name;
}

CliParse parse_flags(const V& args, CliOptions& opt, std::string& err) {
  if (const auto name = profile_of(args)) {
    const auto p = parse_profile(*name);
    if (!p) return err = "--profile expects default or paper", CliParse::kError;
    apply_profile(*p, opt.spec.mppi);
  }
  FlagParser p;
  add_task_flags(p, opt);
  add_fault_flags(p, opt);
  add_sampling_flags(p, opt);
  add_profile_option_flags(p, opt);
  add_constraint_and_output_flags(p, opt);
  add_board_flags(p, opt);
  const CliParse parsed = p.parse(args, err);
  if (parsed != CliParse::kOk) return parsed;
  if (opt.compare_host && opt.spec.board_image.empty()) return err = "--compare-host needs --board", CliParse::kError;
  if (opt.spec.board_link_fault_rate > 0.0 && opt.spec.board_image.empty())
    return err = "--link-faults needs --board", CliParse::kError;
  if (opt.spec.board_link_fault_rate > 0.0 && opt.compare_host)
    return err = "--compare-host compares a sound line: not with --link-faults", CliParse::kError;
  if (opt.spec.measured_depth && opt.spec.scheme != Scheme::kClassicalIbvs)
    return err = "--depth applies to c-ibvs only", CliParse::kError;
  if (opt.spec.depth_scale != 1.0 && (!is_image_based(opt.spec.scheme) || opt.spec.measured_depth))
    return err = "--depth-offset applies to the estimated depths of c-ibvs and mppi-ibvs", CliParse::kError;
  if (is_mppi(opt.spec.scheme) && !is_compiled_size(opt.spec.mppi.samples, opt.spec.mppi.horizon)) {
    err = unsupported_size_message(opt.spec.mppi.samples, opt.spec.mppi.horizon);
    return CliParse::kError;
  }
  return CliParse::kOk;
}

}  // namespace

CliParse parse_cli(int argc, char** argv, CliOptions& opt, std::string& err) {
  opt.spec.oMc_desired = paper_desired_pose_1<double>();
  const CliParse parsed = parse_flags(V(argv + 1, argv + argc), opt, err);
  if (parsed != CliParse::kOk) return parsed;
  if (!opt.have_scheme) return err = "--scheme is required", CliParse::kError;
  if (!opt.have_init) return err = "--init is required", CliParse::kError;
  return CliParse::kOk;
}

bool apply_task_flags(const std::vector<std::string>& tokens, CliOptions& opt, std::string& err) {
  const CliParse parsed = parse_flags(tokens, opt, err);
  if (parsed == CliParse::kHelp) err = "--help is not a task flag";
  return parsed == CliParse::kOk;
}

}  // namespace mppi_vs::sim
