// What a visual-servoing task is: the scheme, its MPPI settings and
// profiles, the poses, the simulated sensor's noise and calibration error,
// the robot; run_episode (episode.hpp) runs one.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "mppi_vs/firmware/classical.hpp"
#include "mppi_vs/firmware/frame_predictor.hpp"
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
  /// MPPI-PBVS eq. 18's weights (Table I): w1 on the pose error, w2 on the
  /// 3D points' error (the paper's Table III varies w2).
  double pbvs_w1 = 35.0, pbvs_w2 = 150.0;
  mppi::Weighting weighting = mppi::Weighting::kWholeTrajectory;
  bool keep_nominal_sample = true;
  bool antithetic = true;
  /// Every MPPI scheme: the joint-limit term (mppi/joint_term.hpp), with this
  /// margin inside the robot's limits [m for q0..q2, rad for q3..q5].
  bool joint_limit_term = true;
  double joint_margin = 0.02;
  /// MPPI-3DVS and MPPI-PBVS eq. 18: the image term on the predicted points
  /// (mppi::ImageTerm, mppi/dvs3d_model.hpp), which the paper's schemes do not have.
  bool image_term = true;
  mppi::Smoothing smoothing = mppi::Smoothing::kSavitzkyGolay9;  ///< default: smoothed (smoothing.hpp)
  /// Adaptive temperature (mppi/temperature.hpp): target ESS share, 0 = off.
  double ess_fraction = 0.1;
  double lambda_min = 1e-6, lambda_max = 1e9;
  /// Proposal groups (mppi/proposals.hpp): shares of K around the classical
  /// law's sequence and around zero; the classical law's gain [1/s].
  double ancillary_fraction = 0.25, brake_fraction = 0.0;
  double ancillary_gain = 0.5;
  /// The robot's response in the rollouts (MppiParams::lag_s, accel_v,
  /// accel_w): --model-lag TAU, --model-accel A W; off by default.
  double model_lag_s = 0.0;
  double model_accel_v = std::numeric_limits<double>::infinity();
  double model_accel_w = std::numeric_limits<double>::infinity();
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
  /// IBVS: the controller's depths at (re)start, from the frame, scaled by
  /// this (the paper's figure of depth-estimate offsets: 0.5 to 3).
  double depth_scale = 1.0;
  /// A point that leaves the image stops the robot (the paper's P_out rule).
  /// false: the episode goes on with the projected pixels beyond the border,
  /// as ViSP's simulated features do, to count the points that leave
  /// (Table III); a point behind the camera still stops it.
  bool stop_on_point_out = true;
  RobotSimParams robot;
  Faults faults;  ///< of the feature path (none by default)
  /// MPPI: how long it servos on its prediction of late, lost and hidden
  /// points (--no-prediction: enabled = false, the stop policy).
  FramePredictionParams prediction;
  /// --max-frame-age: the frame guard's age bound [s], which is MPPI's
  /// latency compensation's (0: none); nullopt: FrameGuardConfig's default.
  std::optional<double> max_frame_age_s;
  /// Campaign early stop (see EarlyStop in run_episode): end the episode at a
  /// joint-limit stop, or once the pose has met the R_LM test for hold_s.
  bool early_stop = false;
  double early_stop_hold_s = 10.0;  ///< [s]
  /// --board: the controller runs in this firmware image under QEMU, in
  /// lockstep with the world (board_link.hpp); empty: on the host.
  std::string board_image;
  /// --link-faults: with board_image, the share of frames the simulated
  /// line loses in each direction (BoardLink::set_line_faults).
  double board_link_fault_rate = 0.0;
};

/// The lambda a task runs with: the given one, else 0.5 (classical) or the
/// MPPI scheme's Table I temperature (mppi::kPaperLambda*, params.hpp).
double effective_lambda(const TaskSpec& spec);

/// The twist bounds a classical law scales its command into [m/s, rad/s]:
/// the Afma6's, or --vmax / --wmax where tighter (MPPI's ancillary law gets
/// the same from its core: mppi::bound_by).
struct TwistBounds {
  double v_max, w_max;
};
TwistBounds law_twist_bounds(const TaskSpec& spec);

}  // namespace mppi_vs::sim
