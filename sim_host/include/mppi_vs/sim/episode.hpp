// One visual-servoing episode in the simulated world, scored with the
// paper's metrics (Section IV-A, docs/protocol.md).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mppi_vs/firmware/classical.hpp"
#include "mppi_vs/firmware/mppi/params.hpp"
#include "mppi_vs/firmware/mppi/pbvs_model.hpp"
#include "mppi_vs/sim/camera_sim.hpp"
#include "mppi_vs/sim/faults.hpp"
#include "mppi_vs/sim/robot_sim.hpp"

namespace mppi_vs::sim {

enum class Scheme { kClassicalIbvs, kClassical3dvs, kClassicalPbvs, kMppiIbvs, kMppi3dvs, kMppiPbvs };

/// Parses "c-ibvs", "c-3dvs", "c-pbvs", "mppi-ibvs", "mppi-3dvs", "mppi-pbvs".
std::optional<Scheme> parse_scheme(const std::string& name);
const char* scheme_name(Scheme s);
bool is_mppi(Scheme s);
bool is_image_based(Scheme s);

/// MPPI settings of a task. The defaults are the project's recommendation
/// (Profile::kDefault): Table I plus antithetic pairs, the noise-free
/// samples, the joint-limit term, the adaptive temperature and the ancillary
/// proposal, each beyond the paper; Profile::kPaper is Table I as printed.
struct MppiSpec {
  int samples = 2000;  ///< K, one of the compiled configurations
  int horizon = 175;   ///< T
  /// The paper's Sigma_u numbers (Table I: 0.02 0.01 0.01 0.02 0.02 0.01) and
  /// how they are read (mppi::SigmaReading; default std-dev + cost Sigma).
  Vec6<double> sigma_u = (Vec6<double>() << 0.02, 0.01, 0.01, 0.02, 0.02, 0.01).finished();
  mppi::SigmaReading sigma_reading = mppi::SigmaReading::kStdDevAndCost;
  double v_max = std::numeric_limits<double>::infinity();  ///< |v_i| bound of g(v) [m/s]
  double w_max = std::numeric_limits<double>::infinity();  ///< |w_i| bound [rad/s]
  double z_max = std::numeric_limits<double>::infinity();  ///< IBVS 3D constraint on depths [m]
  mppi::PbvsVisibility visibility = mppi::PbvsVisibility::kNone;
  mppi::Weighting weighting = mppi::Weighting::kWholeTrajectory;
  bool keep_nominal_sample = true;
  bool antithetic = true;
  /// Every MPPI scheme: the joint-limit term (mppi/joint_term.hpp), with this
  /// margin inside the robot's limits [m for q0..q2, rad for q3..q5].
  bool joint_limit_term = true;
  double joint_margin = 0.02;
  /// MPPI-3DVS and MPPI-PBVS eq. 18: the image term on the predicted points
  /// (mppi::add_image_term), which the paper's schemes do not have.
  bool image_term = true;
  mppi::Smoothing smoothing = mppi::Smoothing::kSavitzkyGolay9;  ///< default: smoothed (smoothing.hpp)
  /// Adaptive temperature (mppi/temperature.hpp): target ESS share, 0 = off.
  double ess_fraction = 0.1;
  double lambda_min = 1e-6, lambda_max = 1e9;
  /// Proposal groups (mppi/proposals.hpp): shares of K around the classical
  /// law's sequence and around zero; the classical law's gain [1/s].
  double ancillary_fraction = 0.25, brake_fraction = 0.0;
  double ancillary_gain = 0.5;
  std::uint64_t seed = 1;
  int threads = 1;
};

/// The named MPPI configurations: kDefault, MppiSpec's defaults; kPaper,
/// Table I as printed (one proposal around the plan, i.i.d. noise, a fixed
/// temperature, no joint term), which reproduces the paper's Table II.
enum class Profile { kDefault, kPaper };
/// Parses "default" or "paper".
std::optional<Profile> parse_profile(const std::string& name);
/// Sets every MPPI option the profile names (the mechanisms beyond the
/// paper); sizes, bounds, Sigma_u, seeds and threads are left as they are.
void apply_profile(Profile profile, MppiSpec& m);

/// Relative errors of the controller's camera model (Tests 15-17).
struct CalibrationError {
  double df = 0.0, drho_u = 0.0, drho_v = 0.0, du0 = 0.0, dv0 = 0.0;
};

struct TaskSpec {
  Scheme scheme = Scheme::kClassicalIbvs;
  InteractionCase l_case = InteractionCase::kCurrent;
  bool measured_depth = false;   ///< C-IBVS: L_hat from the true depths (--depth true), not the propagated ones
  std::optional<double> lambda;  ///< classical gain [1/s] or MPPI temperature; default by scheme
  MppiSpec mppi;
  Pose<double> oMc_init;
  Pose<double> oMc_desired;
  double duration_s = 60.0;
  double dt = 0.02;  ///< control period [s]
  SensorNoise noise;
  CalibrationError calibration;
  std::uint64_t seed = 1;
  RobotSimParams robot;
  Faults faults;  ///< of the feature path (none by default)
  /// Campaign early stop (see EarlyStop in run_episode): end the episode at a
  /// joint-limit stop, or once the pose has met the R_LM test for hold_s.
  bool early_stop = false;
  double early_stop_hold_s = 10.0;  ///< [s]
};

/// One control period of the trajectory.
struct TrajectorySample {
  double t = 0.0;                           ///< [s]
  afma6::Joints<double> q;                  ///< joints after the step
  Vec6<double> v_c;                         ///< commanded twist (camera frame)
  Pose<double> oMc;                         ///< camera pose before the step
  std::array<Vec2<double>, kNumPoints> uv;  ///< true pixels before the step
  double feature_error = 0.0;               ///< the convergence metric (px or m)
  Status status = Status::kOk;
  bool joint_limit_stop = false;
  double effective_samples = 0.0;  ///< MPPI: (sum w)^2 / sum w^2 of the step
  double compute_ms = 0.0;         ///< controller time of the step [ms]
};

/// The paper's outcome classes (Section IV-A) are exclusive: P_out if a point
/// left the image (the robot stops at once, the episode ends); else success
/// if the final pose meets the R_LM test; else R_JL if the robot was stopped
/// on a joint limit at some time (the paper's task #45: MPPI-IBVS touches the
/// q2 limit at 3.16 s, escapes at 5.8 s and counts as a success); else R_LM.
struct EpisodeResult {
  bool converged = false;                    ///< the convergence rule held at some step
  std::optional<double> convergence_time_s;  ///< first time it held
  bool r_lm = false;                         ///< failure: final pose outside the MSE thresholds (local minimum)
  bool p_out = false;                        ///< failure: a point left the image (the robot stopped)
  bool r_jl = false;                         ///< failure: not at the goal, after a joint-limit stop
  bool success = false;
  const char* failure = "none";    ///< "none", "p_out", "r_jl" or "r_lm": the flag that is set
  int joint_limit_stop_steps = 0;  ///< steps on which the robot stopped on a limit (whatever the outcome)
  double final_translation_error_m = 0.0;
  double final_rotation_error_deg = 0.0;
  double final_feature_error = 0.0;
  double max_compute_ms = 0.0;  ///< slowest control step [ms]
  int steps = 0;
  bool stopped_early = false;  ///< ended by TaskSpec::early_stop before duration_s
  /// Over every command sent: all components finite, and the largest |v_i|
  /// and |w_i| [m/s, rad/s] (to check the bounds under faults).
  bool commands_finite = true;
  double max_abs_v = 0.0, max_abs_w = 0.0;
  int faulted_steps = 0;  ///< steps whose status was not kOk
};

/// Convergence rule: |e| < 0.6 px on the 8 pixel errors (IBVS), |e| < 3 mm on
/// the 12 point errors (3DVS) or on c*t_c (PBVS).
double convergence_threshold(Scheme s);

/// The lambda a task runs with: the given one, else 0.5 (classical) or the
/// MPPI scheme's Table I temperature (mppi::kPaperLambda*, params.hpp).
double effective_lambda(const TaskSpec& spec);

/// Runs the episode; appends one sample per period to trajectory if given.
/// With spec.early_stop the episode ends (stopped_early) when its outcome is
/// fixed or, heuristically, settled: (a) a classical law on noise-free
/// features stopped on a joint limit (the same inputs then give the same
/// command forever); (b) the robot has sat on a joint limit for
/// early_stop_hold_s (scored as it stands: R_JL); (c) the convergence rule has
/// held and the pose has met the R_LM test at every step for
/// early_stop_hold_s (scored: success). (b) and (c) are heuristics for a
/// stochastic controller; the campaign measures them against full runs.
/// Returns nullopt (and says why in error) if the task cannot start: the
/// initial pose is out of the robot's reach or a point is outside the image.
std::optional<EpisodeResult> run_episode(const TaskSpec& spec, std::vector<TrajectorySample>* trajectory,
                                         std::string* error);

struct HostController;
/// Builds an episode's controller from the task, the target as the controller
/// sees it (float) and the controller's intrinsics; nullptr with the reason
/// in error. make_controller (controllers.hpp) is the simulator's.
using ControllerFactory = std::function<std::unique_ptr<HostController>(const TaskSpec&, const VisualTarget<float>&,
                                                                        const CameraIntrinsics<float>&, std::string*)>;

/// run_episode with a controller of the caller's in the same world and loop
/// (the ViSP cross-checks of tests/visp/ drive vpServo through it).
std::optional<EpisodeResult> run_episode(const TaskSpec& spec, const ControllerFactory& make_controller,
                                         std::vector<TrajectorySample>* trajectory, std::string* error);

}  // namespace mppi_vs::sim
