// One visual-servoing episode in the simulated world, scored with the
// paper's metrics (Section IV-A, docs/protocol.md).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mppi_vs/sim/task.hpp"

namespace mppi_vs::sim {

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

/// --board with line faults (BoardLink::set_line_faults): the frames the
/// simulated line lost or corrupted, per kind, and the periods whose
/// statuses on the board were not what the losses imply (the frame status
/// kNoFrame exactly without an intact features frame, the status
/// kNoJointReading exactly without an intact answer): 0 when the board
/// rejected every bad frame and lost no good one.
/// How the controller used the feature path (frame_predictor.hpp), and how
/// smooth its commands were.
struct FeaturePathCounts {
  std::map<std::string, int> faulted_by_status;  ///< faulted_steps by status name ("frame_too_old", ...)
  int late_frames = 0;                           ///< periods servoed on a frame captured earlier, moved to now
  int bridged_periods = 0;                       ///< periods without a usable frame, servoed on the prediction
  int predicted_points = 0;                      ///< periods with one or two points predicted (hidden or gated)
  int gated_points = 0;                          ///< measured points the gate refused, over all periods
  int zero_commands_bridged = 0;                 ///< bridged periods that still commanded exactly zero
  /// The largest change of a command component between consecutive periods
  /// [m/s, rad/s]: stop-and-go shows here.
  double max_dv = 0.0, max_dw = 0.0;
};

struct LinkFaultCounts {
  int features_lost = 0, answers_lost = 0;                     ///< to the board
  int requests_lost = 0, commands_lost = 0, reports_lost = 0;  ///< from it
  int status_mismatches = 0;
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
  int points_out = 0;                        ///< how many of the 4 points left the image at some time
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
  FeaturePathCounts feature_path;
  /// With TaskSpec::board_image: the board's compute time per period, on
  /// its own clock (the Cortex-M7 timing model at 600 MHz, without the
  /// divide and square-root stalls), over the periods that ran a step.
  struct BoardTiming {
    int steps = 0;
    double mean_ms = 0.0, p99_ms = 0.0, max_ms = 0.0;
    int overruns = 0;                     ///< periods whose step ran out of the board's budget (kDeadlineOverrun)
    std::optional<LinkFaultCounts> link;  ///< with line faults
  };
  std::optional<BoardTiming> board;
  /// MPPI on the host: the weights' temperature over the periods whose
  /// status was ok (fixed, or chosen each period for the ESS target).
  struct TemperatureRange {
    double min = 0.0, median = 0.0, max = 0.0;
  };
  std::optional<TemperatureRange> temperature;
};

/// Convergence rule: |e| < 0.6 px on the 8 pixel errors (IBVS), |e| < 3 mm on
/// the 12 point errors (3DVS) or on c*t_c (PBVS).
double convergence_threshold(Scheme s);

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
