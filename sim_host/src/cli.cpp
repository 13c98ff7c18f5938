#include "cli.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace mppi_vs::sim {

const char* cli_help() {
  return R"(Usage: mppi_vs_sim --scheme c-ibvs|c-3dvs|c-pbvs --init tx ty tz tux tuy tuz [options]

Runs one visual-servoing task on the simulated Afma6 gantry (eye-in-hand
camera, four points) and prints a JSON summary.

Poses are the camera pose in the object frame, oPc = (t, theta-u), as the paper
writes them: translation in metres, theta-u in degrees.

  --scheme S          controller: c-ibvs, c-3dvs or c-pbvs (required)
  --case N            IBVS interaction matrix: 0 current features and
                      propagated depth, 1 current features and desired depth,
                      2 desired features and depth, 3 mean of 0 and 2 (default 0)
  --lambda L          gain of the classical law, > 0 [1/s] (default 0.5)
  --init 6 numbers    initial camera pose (required)
  --desired 6 numbers desired camera pose (default oPc1* = 0 0 -0.75 0 0 0);
                      'pc2' selects oPc2* = 0.076 0.202 -0.727 10 -10 -15
  --duration S        simulated time [s] (default 60)
  --noise             uniform noise +-1 px on the pixels, +-0.5 cm on 3D points
  --calib DF DRU DRV DU0 DV0
                      relative errors of the controller's camera model: focal
                      length, pixel sizes rho_u, rho_v, principal point u0, v0
                      (e.g. 0.3 -0.2 0.2 -0.15 0.15 for the paper's Test 17)
  --seed N            seed of the sensor noise (default 1)
  --joint-limits legacy|visp37
                      Afma6 joint limits: before ViSP 3.7 (default) or 3.7's
  --trajectory FILE   write one CSV row per control period
  --summary-json FILE write the JSON summary to FILE ('-': stdout, default)
  --help              this text

Summary fields: converged, convergence_time_s (first time the error is below
0.6 px for IBVS, 3 mm for 3DVS and PBVS; null if never), r_lm, p_out, r_jl
(0/1, the paper's failure flags), success, final_translation_error_m,
final_rotation_error_deg, steps.

Exit status: 0 on a completed run (whatever its outcome), 2 on bad arguments
or an initial pose that cannot be reached or does not see all four points.
)";
}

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

// Reads n numbers after argv[i]; advances i.
bool read_numbers(int argc, char** argv, int& i, int n, double* out, std::string& err) {
  const std::string flag = argv[i];
  for (int k = 0; k < n; ++k) {
    if (i + 1 >= argc || !to_double(argv[i + 1], out[k])) {
      err = flag + " expects " + std::to_string(n) + " number" + (n > 1 ? "s" : "");
      return false;
    }
    ++i;
  }
  return true;
}

Pose<double> pose_from(const double* p) { return pose_from_paper(p[0], p[1], p[2], p[3], p[4], p[5]); }

}  // namespace

CliParse parse_cli(int argc, char** argv, CliOptions& opt, std::string& err) {
  bool have_scheme = false, have_init = false;
  opt.spec.oMc_desired = paper_desired_pose_1<double>();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* next = i + 1 < argc ? argv[i + 1] : nullptr;
    double num[6];
    long n = 0;
    if (a == "--help" || a == "-h") return CliParse::kHelp;
    if (a == "--scheme") {
      const auto s = next ? parse_scheme(next) : std::nullopt;
      if (!s) return err = "--scheme expects c-ibvs, c-3dvs or c-pbvs", CliParse::kError;
      opt.spec.scheme = *s;
      have_scheme = true;
      ++i;
    } else if (a == "--case") {
      if (!to_int(next, n) || n < 0 || n > 3) return err = "--case expects 0, 1, 2 or 3", CliParse::kError;
      opt.spec.l_case = static_cast<InteractionCase>(n);
      ++i;
    } else if (a == "--lambda") {
      if (!to_double(next, num[0]) || !(num[0] > 0.0)) return err = "--lambda expects a number > 0", CliParse::kError;
      opt.spec.lambda = num[0];
      ++i;
    } else if (a == "--init") {
      if (!read_numbers(argc, argv, i, 6, num, err)) return CliParse::kError;
      opt.spec.oMc_init = pose_from(num);
      have_init = true;
    } else if (a == "--desired") {
      if (next && std::string(next) == "pc2") {
        opt.spec.oMc_desired = paper_desired_pose_2<double>();
        ++i;
      } else {
        if (!read_numbers(argc, argv, i, 6, num, err)) return CliParse::kError;
        opt.spec.oMc_desired = pose_from(num);
      }
    } else if (a == "--duration") {
      if (!to_double(next, num[0]) || !(num[0] > 0.0) || num[0] > 1e5)
        return err = "--duration expects seconds in (0, 1e5]", CliParse::kError;
      opt.spec.duration_s = num[0];
      ++i;
    } else if (a == "--noise") {
      opt.spec.noise = SensorNoise{1.0, 0.005};
    } else if (a == "--calib") {
      if (!read_numbers(argc, argv, i, 5, num, err)) return CliParse::kError;
      for (int k = 0; k < 5; ++k)
        if (!(num[k] > -1.0)) return err = "--calib errors must be > -1 (relative)", CliParse::kError;
      opt.spec.calibration = CalibrationError{num[0], num[1], num[2], num[3], num[4]};
    } else if (a == "--seed") {
      if (!to_int(next, n) || n < 0) return err = "--seed expects a non-negative integer", CliParse::kError;
      opt.spec.seed = static_cast<std::uint64_t>(n);
      ++i;
    } else if (a == "--joint-limits") {
      const std::string v = next ? next : "";
      if (v == "legacy")
        opt.spec.robot.limits = afma6::JointLimits<double>::legacy();
      else if (v == "visp37")
        opt.spec.robot.limits = afma6::JointLimits<double>::visp37();
      else
        return err = "--joint-limits expects legacy or visp37", CliParse::kError;
      ++i;
    } else if (a == "--trajectory" || a == "--summary-json") {
      if (!next) return err = a + " expects a file name", CliParse::kError;
      (a == "--trajectory" ? opt.trajectory_path : opt.summary_path) = next;
      ++i;
    } else {
      return err = "unknown argument '" + a + "'", CliParse::kError;
    }
  }
  if (!have_scheme) return err = "--scheme is required", CliParse::kError;
  if (!have_init) return err = "--init is required", CliParse::kError;
  return CliParse::kOk;
}

}  // namespace mppi_vs::sim
