#include "mppi_vs/sim/cli.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <map>

#include "mppi_vs/sim/controllers.hpp"

namespace mppi_vs::sim {

namespace {

bool to_double(const char* s, double& out) {
  if (!s) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s, &end);
  return end != s && *end == '\0' && errno == 0 && std::isfinite(out);
}

bool to_int(const char* s, long& out) {
  if (!s) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtol(s, &end, 10);
  return end != s && *end == '\0' && errno == 0;
}

// The arguments after a flag; take() consumes them.
struct Args {
  int argc;
  char** argv;
  int i;
  const char* peek() const { return i + 1 < argc ? argv[i + 1] : nullptr; }
  const char* take() { return i + 1 < argc ? argv[++i] : nullptr; }
  bool numbers(int n, double* out) {
    for (int k = 0; k < n; ++k)
      if (!to_double(take(), out[k])) return false;
    return true;
  }
  bool positive(double& out) { return to_double(take(), out) && out > 0.0; }
};

using Handler = std::function<std::string(Args&, CliOptions&)>;  // returns an error or ""

// One of a few named values: sets out, or returns err.
template <class E>
std::string choose(Args& a, std::initializer_list<std::pair<const char*, E>> names, E& out, const char* err) {
  const std::string v = a.take() ? a.argv[a.i] : "";
  for (const auto& n : names)
    if (v == n.first) {
      out = n.second;
      return "";
    }
  return err;
}

// Six positive numbers.
std::string six_positive(Args& a, Vec6<double>& out, const char* err) {
  Vec6<double> s;
  if (!a.numbers(6, s.data())) return err;
  for (int i = 0; i < 6; ++i)
    if (!(s(i) > 0.0) || !(s(i) <= 100.0)) return err;
  out = s;
  return "";
}

Pose<double> pose_from(const double* p) { return pose_from_paper(p[0], p[1], p[2], p[3], p[4], p[5]); }

std::string pose_flag(Args& a, Pose<double>& pose, const char* flag) {
  double p[6];
  if (!a.numbers(6, p)) return std::string(flag) + " expects 6 numbers: tx ty tz [m] tux tuy tuz [deg]";
  pose = pose_from(p);
  return "";
}

std::map<std::string, Handler> task_handlers() {
  std::map<std::string, Handler> h;
  h["--scheme"] = [](Args& a, CliOptions& o) -> std::string {
    const char* v = a.take();
    const auto s = v ? parse_scheme(v) : std::nullopt;
    if (!s) return "--scheme expects c-ibvs, c-3dvs, c-pbvs, mppi-ibvs, mppi-3dvs or mppi-pbvs";
    o.spec.scheme = *s;
    o.have_scheme = true;
    return "";
  };
  h["--init"] = [](Args& a, CliOptions& o) {
    o.have_init = true;
    return pose_flag(a, o.spec.oMc_init, "--init");
  };
  h["--desired"] = [](Args& a, CliOptions& o) {
    if (a.peek() && std::string(a.peek()) == "pc2") {
      a.take();
      o.spec.oMc_desired = paper_desired_pose_2<double>();
      return std::string();
    }
    return pose_flag(a, o.spec.oMc_desired, "--desired");
  };
  h["--case"] = [](Args& a, CliOptions& o) -> std::string {
    long n = 0;
    if (!to_int(a.take(), n) || n < 0 || n > 3) return "--case expects 0, 1, 2 or 3";
    o.spec.l_case = static_cast<InteractionCase>(n);
    return "";
  };
  h["--depth"] = [](Args& a, CliOptions& o) -> std::string {
    const char* s = a.take();
    const std::string d = s ? s : "";
    if (d != "estimated" && d != "true") return "--depth expects estimated or true";
    o.spec.measured_depth = d == "true";
    return "";
  };
  h["--lambda"] = [](Args& a, CliOptions& o) -> std::string {
    double v;
    if (!a.positive(v)) return "--lambda expects a number > 0";
    o.spec.lambda = v;
    return "";
  };
  h["--duration"] = [](Args& a, CliOptions& o) -> std::string {
    double v;
    if (!a.positive(v) || v > 1e5) return "--duration expects seconds in (0, 1e5]";
    o.spec.duration_s = v;
    return "";
  };
  h["--noise"] = [](Args&, CliOptions& o) {
    o.spec.noise = SensorNoise{1.0, 0.005};
    return std::string();
  };
  h["--calib"] = [](Args& a, CliOptions& o) -> std::string {
    double e[5];
    if (!a.numbers(5, e)) return "--calib expects 5 numbers";
    for (double x : e)
      if (!(x > -1.0)) return "--calib errors must be > -1 (relative)";
    o.spec.calibration = CalibrationError{e[0], e[1], e[2], e[3], e[4]};
    return "";
  };
  h["--seed"] = [](Args& a, CliOptions& o) -> std::string {
    long n = 0;
    if (!to_int(a.take(), n) || n < 0) return "--seed expects a non-negative integer";
    o.spec.seed = o.spec.mppi.seed = static_cast<std::uint64_t>(n);
    return "";
  };
  h["--joint-limits"] = [](Args& a, CliOptions& o) {
    return choose<afma6::JointLimits<double>>(
        a, {{"legacy", afma6::JointLimits<double>::legacy()}, {"visp37", afma6::JointLimits<double>::visp37()}},
        o.spec.robot.limits, "--joint-limits expects legacy or visp37");
  };
  return h;
}

void add_mppi_handlers(std::map<std::string, Handler>& h) {
  h["--samples"] = [](Args& a, CliOptions& o) -> std::string {
    long n = 0;
    if (!to_int(a.take(), n) || n < 1) return "--samples expects a positive integer";
    o.spec.mppi.samples = static_cast<int>(n);
    return "";
  };
  h["--horizon"] = [](Args& a, CliOptions& o) -> std::string {
    long n = 0;
    if (!to_int(a.take(), n) || n < 1) return "--horizon expects a positive integer";
    o.spec.mppi.horizon = static_cast<int>(n);
    return "";
  };
  h["--sigma"] = [](Args& a, CliOptions& o) {
    return six_positive(a, o.spec.mppi.sigma_u, "--sigma expects 6 numbers in (0, 100]");
  };
  h["--sigma-reading"] = [](Args& a, CliOptions& o) {
    return choose<mppi::SigmaReading>(a,
                                      {{"std-cost", mppi::SigmaReading::kStdDevAndCost},
                                       {"std", mppi::SigmaReading::kStdDev},
                                       {"variance", mppi::SigmaReading::kVariance}},
                                      o.spec.mppi.sigma_reading, "--sigma-reading expects std-cost, std or variance");
  };
  h["--weighting"] = [](Args& a, CliOptions& o) {
    return choose<mppi::Weighting>(
        a, {{"whole", mppi::Weighting::kWholeTrajectory}, {"cost-to-go", mppi::Weighting::kCostToGo}},
        o.spec.mppi.weighting, "--weighting expects whole or cost-to-go");
  };
  h["--smoothing"] = [](Args& a, CliOptions& o) {
    return choose<mppi::Smoothing>(a, {{"none", mppi::Smoothing::kNone}, {"savgol", mppi::Smoothing::kSavitzkyGolay9}},
                                   o.spec.mppi.smoothing, "--smoothing expects none or savgol");
  };
  h["--profile"] = [](Args& a, CliOptions&) {
    a.take();  // applied before every other flag (apply_profile_flag)
    return std::string();
  };
  // Each switch of the profiles, on and off.
  const std::pair<const char*, bool MppiSpec::*> switches[] = {{"keep-nominal", &MppiSpec::keep_nominal_sample},
                                                               {"joint-limit-term", &MppiSpec::joint_limit_term},
                                                               {"antithetic", &MppiSpec::antithetic},
                                                               {"image-term", &MppiSpec::image_term}};
  for (const auto& [name, member] : switches) {
    h[std::string("--") + name] = [member = member](Args&, CliOptions& o) {
      o.spec.mppi.*member = true;
      return std::string();
    };
    h[std::string("--no-") + name] = [member = member](Args&, CliOptions& o) {
      o.spec.mppi.*member = false;
      return std::string();
    };
  }
  h["--ess-target"] = [](Args& a, CliOptions& o) -> std::string {
    double v;
    if (!to_double(a.take(), v) || !(v >= 0.0 && v <= 1.0)) return "--ess-target expects a share in [0, 1] (0: off)";
    o.spec.mppi.ess_fraction = v;
    return "";
  };
  h["--lambda-range"] = [](Args& a, CliOptions& o) -> std::string {
    double r[2];
    if (!a.numbers(2, r) || !(r[0] > 0.0) || !(r[1] >= r[0]) || r[1] > 1e30)
      return "--lambda-range expects 0 < LO <= HI";
    o.spec.mppi.lambda_min = r[0];
    o.spec.mppi.lambda_max = r[1];
    return "";
  };
  h["--ancillary"] = [](Args& a, CliOptions& o) -> std::string {
    double v;
    if (!to_double(a.take(), v) || !(v >= 0.0 && v < 1.0)) return "--ancillary expects a share in [0, 1)";
    o.spec.mppi.ancillary_fraction = v;
    return "";
  };
  h["--brake"] = [](Args& a, CliOptions& o) -> std::string {
    double v;
    if (!to_double(a.take(), v) || !(v >= 0.0 && v < 1.0)) return "--brake expects a share in [0, 1)";
    o.spec.mppi.brake_fraction = v;
    return "";
  };
  h["--ancillary-gain"] = [](Args& a, CliOptions& o) -> std::string {
    double v;
    if (!a.positive(v) || v > 100.0) return "--ancillary-gain expects a gain in (0, 100] [1/s]";
    o.spec.mppi.ancillary_gain = v;
    return "";
  };
  h["--threads"] = [](Args& a, CliOptions& o) -> std::string {
    long n = 0;
    if (!to_int(a.take(), n) || n < 1 || n > 4) return "--threads expects 1, 2, 3 or 4";
    o.spec.mppi.threads = static_cast<int>(n);
    return "";
  };
}

void add_fault_handlers(std::map<std::string, Handler>& h) {
  h["--drop-rate"] = [](Args& a, CliOptions& o) -> std::string {
    double p = -1.0;
    if (!to_double(a.take(), p) || !(p >= 0.0 && p < 1.0)) return "--drop-rate expects a probability in [0, 1)";
    o.spec.faults.drop_rate = p;
    return "";
  };
  h["--latency"] = [](Args& a, CliOptions& o) -> std::string {
    long n = 0;
    if (!to_int(a.take(), n) || n < 0 || n > 50) return "--latency expects 0..50 periods";
    o.spec.faults.latency_frames = static_cast<int>(n);
    return "";
  };
  h["--noise-burst"] = [](Args& a, CliOptions& o) -> std::string {
    double b[3];
    if (!a.numbers(3, b) || b[0] < 0.0 || b[1] < 0.0 || b[2] < 0.0)
      return "--noise-burst expects START DURATION [s] PX, all >= 0";
    o.spec.faults.burst_start_s = b[0], o.spec.faults.burst_duration_s = b[1], o.spec.faults.burst_px = b[2];
    return "";
  };
  h["--occlude"] = [](Args& a, CliOptions& o) -> std::string {
    double b[3];
    if (!a.numbers(3, b) || !(b[0] == 1 || b[0] == 2 || b[0] == 3 || b[0] == 4) || b[1] < 0.0 || b[2] < 0.0)
      return "--occlude expects POINT (1..4) START DURATION [s]";
    o.spec.faults.occluded_point = static_cast<int>(b[0]) - 1;
    o.spec.faults.occlusion_start_s = b[1], o.spec.faults.occlusion_duration_s = b[2];
    return "";
  };
}

void add_constraint_handlers(std::map<std::string, Handler>& h) {
  h["--vmax"] = [](Args& a, CliOptions& o) {
    return a.positive(o.spec.mppi.v_max) ? "" : "--vmax expects a number > 0";
  };
  h["--wmax"] = [](Args& a, CliOptions& o) {
    return a.positive(o.spec.mppi.w_max) ? "" : "--wmax expects a number > 0";
  };
  h["--zmax"] = [](Args& a, CliOptions& o) {
    return a.positive(o.spec.mppi.z_max) ? "" : "--zmax expects a depth > 0 [m]";
  };
  h["--visibility"] = [](Args& a, CliOptions& o) {
    return choose<mppi::PbvsVisibility>(a,
                                        {{"none", mppi::PbvsVisibility::kNone},
                                         {"eq17", mppi::PbvsVisibility::kEq17},
                                         {"eq18", mppi::PbvsVisibility::kEq18}},
                                        o.spec.mppi.visibility, "--visibility expects none, eq17 or eq18");
  };
}

void add_output_handlers(std::map<std::string, Handler>& h) {
  h["--trajectory"] = [](Args& a, CliOptions& o) -> std::string {
    if (!a.take()) return "--trajectory expects a file name";
    o.trajectory_path = a.argv[a.i];
    return "";
  };
  h["--summary-json"] = [](Args& a, CliOptions& o) -> std::string {
    if (!a.take()) return "--summary-json expects a file name or -";
    o.summary_path = a.argv[a.i];
    return "";
  };
}

}  // namespace

namespace {

// --profile first, wherever it stands (the last one wins), so that every
// other flag overrides it.
std::string apply_profile_flag(int argc, char** argv, CliOptions& opt) {
  const char* name = nullptr;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--profile") name = i + 1 < argc ? argv[i + 1] : "";
  if (!name) return "";
  const auto p = parse_profile(name);
  if (!p) return "--profile expects default or paper";
  apply_profile(*p, opt.spec.mppi);
  return "";
}

CliParse parse_flags(int argc, char** argv, CliOptions& opt, std::string& err) {
  err = apply_profile_flag(argc, argv, opt);
  if (!err.empty()) return CliParse::kError;
  auto handlers = task_handlers();
  add_fault_handlers(handlers);
  add_mppi_handlers(handlers);
  add_constraint_handlers(handlers);
  add_output_handlers(handlers);
  for (Args a{argc, argv, 1}; a.i < argc; ++a.i) {
    const std::string flag = argv[a.i];
    if (flag == "--help" || flag == "-h") return CliParse::kHelp;
    const auto it = handlers.find(flag);
    if (it == handlers.end()) return err = "unknown argument '" + flag + "'", CliParse::kError;
    err = it->second(a, opt);
    if (!err.empty()) return CliParse::kError;
  }
  if (is_mppi(opt.spec.scheme) && !is_compiled_size(opt.spec.mppi.samples, opt.spec.mppi.horizon)) {
    err = unsupported_size_message(opt.spec.mppi.samples, opt.spec.mppi.horizon);
    return CliParse::kError;
  }
  return CliParse::kOk;
}

}  // namespace

CliParse parse_cli(int argc, char** argv, CliOptions& opt, std::string& err) {
  opt.spec.oMc_desired = paper_desired_pose_1<double>();
  const CliParse parsed = parse_flags(argc, argv, opt, err);
  if (parsed != CliParse::kOk) return parsed;
  if (!opt.have_scheme) return err = "--scheme is required", CliParse::kError;
  if (!opt.have_init) return err = "--init is required", CliParse::kError;
  if (opt.spec.measured_depth && opt.spec.scheme != Scheme::kClassicalIbvs)
    return err = "--depth applies to c-ibvs only", CliParse::kError;
  return CliParse::kOk;
}

bool apply_task_flags(const std::vector<std::string>& tokens, CliOptions& opt, std::string& err) {
  std::vector<std::string> words{"task"};  // argv[0]
  words.insert(words.end(), tokens.begin(), tokens.end());
  std::vector<char*> argv;
  argv.reserve(words.size());
  for (std::string& w : words) argv.push_back(w.data());
  const CliParse parsed = parse_flags(static_cast<int>(argv.size()), argv.data(), opt, err);
  if (parsed == CliParse::kHelp) err = "--help is not a task flag";
  return parsed == CliParse::kOk;
}

}  // namespace mppi_vs::sim
