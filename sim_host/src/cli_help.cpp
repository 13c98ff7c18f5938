// The text of mppi_vs_sim --help (data, kept apart from the parser).
#include "mppi_vs/sim/cli.hpp"

namespace mppi_vs::sim {

const char* cli_help() {
  return R"(Usage: mppi_vs_sim --scheme SCHEME --init tx ty tz tux tuy tuz [options]

Runs one visual-servoing task on the simulated Afma6 gantry (eye-in-hand
camera, four points) and prints a JSON summary.

Poses are the camera pose in the object frame, oPc = (t, theta-u), as the paper
writes them: translation in metres, theta-u in degrees.

Task:
  --scheme S          c-ibvs, c-3dvs, c-pbvs (classical laws) or
                      mppi-ibvs, mppi-3dvs, mppi-pbvs (required)
  --init 6 numbers    initial camera pose (required)
  --desired 6 numbers desired camera pose (default oPc1* = 0 0 -0.75 0 0 0);
                      'pc2' selects oPc2* = 0.076 0.202 -0.727 10 -10 -15
  --duration S        simulated time [s] (default 60)
  --case N            IBVS interaction matrix L_hat: 0 current features and
                      propagated depth, 1 current features and desired depth,
                      2 desired features and depth, 3 mean of 0 and 2 (default 0)
  --depth estimated|true
                      C-IBVS, cases 0 and 3: the depths of L_hat, propagated
                      from the start's with the executed twist (default), or
                      the true ones each period (ViSP's CURRENT law)
  --depth-offset F    C-IBVS and MPPI-IBVS: the depths known at start are off
                      by the relative offset F, in (-1, 10] (-0.5: half the
                      true depths, 2: three times; default 0)
  --lambda L          > 0: gain of a classical law [1/s] (default 0.5), or the
                      MPPI temperature (default 100 IBVS, 1e-2 3DVS, 1e-3
                      PBVS): of the weights under --profile paper, of the
                      control cost R = lambda/2 inv(Sigma) always
  --noise             uniform noise +-1 px on the pixels, +-0.5 cm on 3D points
  --calib DF DRU DRV DU0 DV0
                      relative errors of the controller's camera model: focal
                      length, pixel sizes rho_u, rho_v, principal point u0, v0
                      (e.g. 0.3 -0.2 0.2 -0.15 0.15 for the paper's Test 17)
  --seed N            seed of the sensor noise and the MPPI streams (default 1)
  --out-of-image stop|continue
                      a point leaving the image stops the robot (default:
                      the paper's P_out), or the features are tracked beyond
                      the border and the summary's points_out counts the
                      points that left (the paper's Table III)
  --joint-limits legacy|visp37
                      Afma6 joint limits: before ViSP 3.7 (default) or 3.7's

Faults of the feature path (none by default):
  --drop-rate P       each period's frame is lost with probability P
  --latency N         frames arrive N periods after capture
  --noise-burst START DURATION PX
                      uniform noise +-PX on every pixel during the window [s]
  --occlude POINTS START DURATION
                      the points (digits 1..4: 1, or 12 for two) are not
                      tracked during the window [s]
  MPPI servos on its prediction (docs/reliability.md): a late frame is moved
  to now through the executed twists, a period without a frame is bridged
  for up to 0.2 s, one or two hidden points are predicted for up to 4 s, a
  point 6 px or more from its prediction is untracked for the period; past
  a bound it commands zero. The classical laws command zero at once on a
  missing frame or a hidden point, and servo a late frame as it is.
  --no-prediction     MPPI as the classical laws (the ablation)
  --prediction-bounds BRIDGE HIDDEN
                      the two bounds [s] (default 0.2 4)
  --gate PX           the gate's radius (default 6; 0: none), growing by
                      20 px/s while a point is not measured
  --max-frame-age S   frames older than S are refused (default 0.2, at most
                      0.3: the prediction's history)

The robot's response (ideal by default):
  --actuator-lag TAU  the executed twist follows the command with a
                      first-order lag of time constant TAU [s]
  --accel-max A W     and changes by at most A [m/s^2], W [rad/s^2]
  --model-lag TAU     MPPI: the rollouts model that lag (the executed twist
                      joins the predicted state, from the robot's odometry)
  --model-accel A W   MPPI: and that acceleration bound

MPPI (defaults: --profile default):
  --profile default|paper
                      default: the project's recommendation, Table I plus
                      --antithetic --keep-nominal --joint-limit-term
                      --image-term --ess-target 0.1 --ancillary 0.25, each
                      beyond the paper; paper: Table I as printed (none of
                      those), which reproduces the paper's Table II. Applied
                      before every other flag, wherever it stands; the flags
                      below override it
  --samples K --horizon T
                      samples and horizon steps, one of the compiled
                      configurations (default 2000 175; see the error message
                      of an unsupported pair for the list)
  --sigma s1 .. s6    the paper's Sigma_u numbers (default Table I:
                      0.02 0.01 0.01 0.02 0.02 0.01)
  --sigma-reading std-cost|std|variance
                      how they are used (the paper is ambiguous): std-cost
                      (default) samples du with standard deviations s and
                      builds the control cost R = lambda/2 inv(diag(s)); std
                      uses s^2 for both; variance uses s for both (the reading
                      of the protocol page, docs/protocol.md)
  --vmax V --wmax W   bounds |v_i| <= V [m/s], |w_i| <= W [rad/s] of the clamp
                      g(v) inside the dynamics (default none), and of the
                      scaling of every law, classical or MPPI's ancillary,
                      where tighter than the Afma6's
  --zmax Z            MPPI-IBVS 3D constraint: penalize depths beyond Z [m]
  --visibility none|eq17|eq18
                      MPPI-PBVS visibility treatment (default none)
  --w1 W --w2 W       MPPI-PBVS eq. 18: the weights of the pose error and of
                      the 3D points' error (Table I: 35 and 150)
  --weighting whole|cost-to-go
                      weights from whole-trajectory costs (default) or from the
                      cost-to-go of each step
  --smoothing savgol|none
                      smooth the control sequence after each update with a
                      9-point quadratic Savitzky-Golay filter (default, as the
                      GPU MPPI the paper builds on does; the paper does not
                      say), or not
  --keep-nominal, --no-keep-nominal
                      keep a noise-free sample in each proposal group
  --antithetic, --no-antithetic
                      draw the samples in antithetic pairs (du, -du)
  --joint-limit-term, --no-joint-limit-term
                      every MPPI scheme: add 1e7 per step to a sample whose
                      predicted joints leave the Afma6 limits less 0.02 m /
                      rad (joints predicted by the twist-to-joint-rate map at
                      the measured joints; the paper proposes it, its tests
                      do not use it)
  --image-term, --no-image-term
                      MPPI-3DVS and MPPI-PBVS eq. 18: add 1e7 per step to a
                      sample whose predicted points leave the image or go
                      behind the camera (MPPI-IBVS's C1 on the 3D points; the
                      paper's schemes do not have it)
  --ess-target G      adaptive temperature: each step, the weights' lambda at
                      which the effective sample size is G x the valid samples
                      (0: off, the fixed --lambda; default 0.1)
  --lambda-range LO HI
                      the range it is searched in (default 1e-6 1e9)
  --ancillary F       share of the samples drawn around the scheme's classical
                      law (C-IBVS, C-3DVS, C-PBVS) rolled out over the horizon,
                      in whole blocks of 16 (0: off; default 0.25)
  --ancillary-gain G  that law's gain lambda_s [1/s] (default 0.5)
  --brake F           share drawn around the zero sequence (default 0)
  --threads N         worker threads for the samples, 1..4 (default 1); the
                      result is bit-identical for any N

The board in the loop (docs/targets.md):
  --board IMAGE       run the controller in the board image (mppi_vs_image_board.elf
                      of the m7 build) under qemu-system-arm, in lockstep with
                      the simulated world; the task must be the image's
                      configuration (mppi-ibvs, CASE #0, --samples 64
                      --horizon 56, the default profile). The summary gains
                      "board": the board's compute time per period (mean,
                      p99, max [ms at 600 MHz on the timing model]) and overruns
  --link-faults P     with --board, the line loses a share P of the frames in
                      each direction (half dropped, half with a bit flipped;
                      seeded); the summary's board.link_faults counts them and
                      the periods whose board status was not what the losses
                      imply (status_mismatches: 0 when the board rejected
                      every bad frame)
  --compare-host      with --board, also run the episode on the host: every
                      period's command bits and status and the summary (less
                      its timing fields and the temperature) must be
                      identical; prints IDENTICAL,
                      or the first differing period and exits with 1

Output:
  --trajectory FILE   write one CSV row per control period
  --summary-json FILE write the JSON summary to FILE ('-': stdout, default)
  --help              this text

Summary fields: lambda (a classical law's gain; MPPI's control-cost
temperature, R = lambda/2 inv(Sigma)), MPPI's temperature (adaptive: whether
the weights' temperature is chosen each period for --ess-target, else it is
lambda; min, median, max: the one used over the periods whose status was
ok, host only), converged, convergence_time_s (first time the error is below
0.6 px for IBVS, 3 mm for 3DVS and PBVS; null if never), r_lm, p_out, r_jl
(0/1, the paper's exclusive outcome classes: p_out if a point left the image,
the robot then stops; else success if the final pose meets the R_LM test
MSE1 < 1e-5 m^2, MSE2 < 1e-4 rad^2; else r_jl if the robot stopped on a joint
limit at some time; else r_lm), points_out (how many of the four points
left the image: at the stop, or with --out-of-image continue over the run),
joint_limit_stop_steps (steps stopped on a limit, also when the controller
got away), success,
final_translation_error_m, final_rotation_error_deg, steps, and over every
command: commands_finite, max_abs_v, max_abs_w [m/s, rad/s], faulted_steps
(periods whose status was not ok), feature_path (faulted_by_status: those
periods by status, e.g. frame_too_old; late_frames, bridged_periods,
predicted_points: periods servoed on a late frame moved to now, on the
prediction alone, with hidden points predicted; gated_points;
zero_commands_bridged; max_dv, max_dw: the largest change of a command
component between periods [m/s, rad/s]).

Exit status: 0 on a completed run (whatever its outcome), 2 on bad arguments
or an initial pose that cannot be reached or does not see all four points,
1 if the board image failed (it died, hung or broke the protocol: the error
names it) or --compare-host found a difference.
)";
}

}  // namespace mppi_vs::sim
