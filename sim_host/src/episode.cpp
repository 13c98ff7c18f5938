#include "mppi_vs/sim/episode.hpp"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <limits>
#include <memory>

#include "mppi_vs/firmware/control_loop.hpp"
#include "mppi_vs/platform/host/host_clock.hpp"
#include "mppi_vs/platform/ports.hpp"
#include "mppi_vs/sim/board_link.hpp"
#include "mppi_vs/sim/controllers.hpp"

namespace mppi_vs::sim {

double convergence_threshold(Scheme s) { return is_image_based(s) ? 0.6 : 0.003; }

namespace {

// Bit i set: point i is behind the camera or projects outside the image.
unsigned points_outside(const CameraView& view, const CameraIntrinsics<double>& cam) {
  unsigned mask = 0;
  for (int i = 0; i < kNumPoints; ++i)
    if (!(view.cP[i](2) > 0.0) || !cam.in_image(view.uv[i])) mask |= 1u << i;
  return mask;
}

bool all_in_front(const CameraView& view) {
  for (const Vec3<double>& cP : view.cP)
    if (!(cP(2) > 0.0)) return false;
  return true;
}

// The convergence metric on the true (noise-free) view.
double feature_error(Scheme s, const CameraView& view, const VisualTarget<double>& target) {
  if (s == Scheme::kClassicalPbvs || s == Scheme::kMppiPbvs) return (target.cdMo * view.cMo.inverse()).t.norm();
  double sq = 0.0;
  for (int i = 0; i < kNumPoints; ++i)
    sq += is_image_based(s) ? (view.uv[i] - target.uv[i]).squaredNorm() : (view.cP[i] - target.cP[i]).squaredNorm();
  return std::sqrt(sq);
}

// The R_LM test on e = oPc - oPc*: MSE1 = (2/6)|e_t|^2 < 1e-5 [m^2] and
// MSE2 = (2/6)|e_r|^2 < 1e-4 [rad^2], e_r the difference of the theta-u vectors.
bool pose_at_goal(const Pose<double>& oMc, const Pose<double>& oMcd) {
  const Vec3<double> e_t = oMc.t - oMcd.t;
  const Vec3<double> e_r = thetau_from_rotation(oMc.R) - thetau_from_rotation(oMcd.R);
  return (2.0 / 6.0) * e_t.squaredNorm() < 1e-5 && (2.0 / 6.0) * e_r.squaredNorm() < 1e-4;
}

void score_final_pose(const Pose<double>& oMc, const Pose<double>& oMcd, EpisodeResult& r) {
  r.final_translation_error_m = (oMc.t - oMcd.t).norm();
  r.final_rotation_error_deg = rad2deg(thetau_from_rotation<double>(oMcd.R.transpose() * oMc.R).norm());
  r.success = !r.p_out && pose_at_goal(oMc, oMcd);
  r.r_jl = !r.p_out && !r.success && r.joint_limit_stop_steps > 0;
  r.r_lm = !r.p_out && !r.success && !r.r_jl;
  r.failure = r.p_out ? "p_out" : r.success ? "none" : r.r_jl ? "r_jl" : "r_lm";
}

void note_command(const Vec6<double>& v, Status s, EpisodeResult& r) {
  r.commands_finite = r.commands_finite && v.allFinite();
  r.max_abs_v = std::max(r.max_abs_v, v.head<3>().cwiseAbs().maxCoeff());
  r.max_abs_w = std::max(r.max_abs_w, v.tail<3>().cwiseAbs().maxCoeff());
  r.faulted_steps += s != Status::kOk;
  if (s != Status::kOk) ++r.feature_path.faulted_by_status[to_string(s)];
}

// The period's use of the feature path, and the change from the last command.
void note_feature_path(const LoopTick<float>& tick, const Vec6<double>& v, const Vec6<double>& v_last,
                       FeaturePathCounts& c) {
  const PredictionReport& p = tick.prediction;
  if (tick.status == Status::kOk) {
    const bool bridged = p.periods_bridged > 0;
    c.bridged_periods += bridged;
    c.late_frames += !bridged && p.frame_age > 0;
    c.predicted_points += !bridged && p.predicted_mask != 0u;
    c.zero_commands_bridged += bridged && v.isZero(0.0);
  }
  c.gated_points += static_cast<int>(std::bitset<kNumPoints>(p.gated_mask).count());
  const Vec6<double> d = (v - v_last).cwiseAbs();
  c.max_dv = std::max(c.max_dv, d.head<3>().maxCoeff());
  c.max_dw = std::max(c.max_dw, d.tail<3>().maxCoeff());
}

// Early-stop bookkeeping (run_episode's comment): consecutive steps at the
// goal and on a joint limit.
struct Settling {
  int at_goal = 0, on_limit = 0, hold = 0;
  bool deterministic_law = false;  // classical law, noise-free features

  // True when the episode can end before step k + 1.
  bool update(bool converged, bool goal, bool limit_stop) {
    at_goal = converged && goal ? at_goal + 1 : 0;
    on_limit = limit_stop ? on_limit + 1 : 0;
    return (deterministic_law && on_limit > 1) || on_limit > hold || at_goal > hold;
  }
};

VisualTarget<float> to_float(const VisualTarget<double>& t) {
  VisualTarget<float> f;
  for (int i = 0; i < kNumPoints; ++i) {
    f.uv[i] = t.uv[i].cast<float>();
    f.cP[i] = t.cP[i].cast<float>();
  }
  f.cdMo = t.cdMo.cast<float>();
  return f;
}

// The loop's clock: simulated time at the start of each period plus the real
// time spent since, so frame ages count periods and compute times are real.
struct SimClock {
  platform::HostClock real;
  std::uint64_t period_start_ns = 0, real_at_start_ns = 0;
  void start_period(std::uint64_t sim_ns) {
    period_start_ns = sim_ns;
    real_at_start_ns = real.now_ns();
  }
  std::uint64_t now_ns() const { return period_start_ns + (real.now_ns() - real_at_start_ns); }
};

using Loop = ControlLoop<float, HostController, SimClock, platform::MailboxFeatureSensor<float>,
                         platform::LatchVelocityActuator<float>, platform::MailboxJointEncoder>;

// The controller side of an episode: what the world hands it each period
// and what it commands.
class ControllerSide {
 public:
  virtual ~ControllerSide() = default;
  /// One period: the frame the sensor delivers (nullopt: none), the loop's
  /// clock at the period's start [ns], the joints [m, rad] read with the
  /// frame. nullopt (and why in error) if the side failed.
  virtual std::optional<LoopTick<float>> period(const std::optional<FeatureFrame<float>>& frame, std::uint64_t start_ns,
                                                const Vec6<double>& q, std::string* error) = 0;
  /// The twist the robot executed over the period [m/s, rad/s].
  virtual void report_applied(const Vec6<float>& v) = 0;
  virtual double effective_samples() const = 0;
  virtual double temperature() const = 0;
  /// The line faults, for a side that has a line.
  virtual std::optional<LinkFaultCounts> link_faults() const { return std::nullopt; }
};

// The firmware's control loop on the host, over mailbox ports.
class HostSide final : public ControllerSide {
 public:
  HostSide(std::unique_ptr<HostController> c, const LoopConfig& config)
      : controller_(std::move(c)), loop_(*controller_, clock_, sensor_, actuator_, encoder_, config) {}
  std::optional<LoopTick<float>> period(const std::optional<FeatureFrame<float>>& frame, std::uint64_t start_ns,
                                        const Vec6<double>& q, std::string*) override {
    if (frame) sensor_.post(*frame);
    clock_.start_period(start_ns);
    encoder_.post(q);
    return loop_.tick();
  }
  void report_applied(const Vec6<float>& v) override { actuator_.report_applied(v); }
  double effective_samples() const override { return controller_->effective_samples(); }
  double temperature() const override { return controller_->temperature(); }

 private:
  std::unique_ptr<HostController> controller_;
  SimClock clock_;
  platform::MailboxFeatureSensor<float> sensor_;
  platform::LatchVelocityActuator<float> actuator_;
  platform::MailboxJointEncoder encoder_;
  Loop loop_;
};

// The board image under QEMU, in lockstep (board_link.hpp). The period's
// start is implicit: the board counts periods of 20 ms itself.
class BoardSide final : public ControllerSide {
 public:
  explicit BoardSide(std::unique_ptr<BoardLink> link) : link_(std::move(link)) {}
  std::optional<LoopTick<float>> period(const std::optional<FeatureFrame<float>>& frame, std::uint64_t,
                                        const Vec6<double>& q, std::string* error) override {
    const auto t = link_->period(frame ? &*frame : nullptr, q, applied_, error);
    if (!t) return std::nullopt;
    LoopTick<float> tick;
    tick.status = t->status;
    tick.frame_status = t->frame_status;
    tick.prediction = t->prediction;
    tick.command = t->command;
    tick.compute_ns = t->compute_ns;
    return tick;
  }
  void report_applied(const Vec6<float>& v) override { applied_ = v; }
  double effective_samples() const override { return std::numeric_limits<double>::quiet_NaN(); }
  double temperature() const override { return std::numeric_limits<double>::quiet_NaN(); }
  std::optional<LinkFaultCounts> link_faults() const override {
    if (!faulty_) return std::nullopt;
    return link_->link_faults();
  }
  void set_line_faults(double rate, std::uint64_t seed) {
    faulty_ = rate > 0.0;
    link_->set_line_faults(rate, seed);
  }

 private:
  std::unique_ptr<BoardLink> link_;
  Vec6<float> applied_ = Vec6<float>::Zero();
  bool faulty_ = false;
};

// The world of one episode.
struct World {
  RobotSim robot;
  CameraSim camera;
  VisualTarget<double> target;
  std::unique_ptr<ControllerSide> side;

  explicit World(const TaskSpec& spec)
      : robot(spec.robot),
        camera(CameraIntrinsics<double>::paper(), paper_object_points<double>(), spec.noise, spec.seed) {}
};

// Places the robot and builds the controller side; false with a reason if the task cannot start.
bool set_up(const TaskSpec& spec, const ControllerFactory& make, World& w, std::string* error) {
  if (!w.robot.set_camera_pose(spec.oMc_init)) {
    if (error) *error = "initial pose is outside the Afma6 joint limits";
    return false;
  }
  if (!w.camera.view(w.robot.camera_pose()).all_visible) {
    if (error) *error = "a point is outside the image at the initial pose";
    return false;
  }
  const auto cam = w.camera.intrinsics();
  w.target = make_target(spec.oMc_desired, w.camera.object_points(), cam);
  if (!spec.board_image.empty()) {
    const std::string mismatch = board_configuration_mismatch(spec);
    if (!mismatch.empty()) {
      if (error) *error = "--board: " + mismatch;
      return false;
    }
    auto link = BoardLink::start(spec.board_image, error);
    if (!link || !link->send_target(to_float(w.target), spec.mppi.seed, error)) return false;
    auto side = std::make_unique<BoardSide>(std::move(link));
    side->set_line_faults(spec.board_link_fault_rate, spec.seed);
    w.side = std::move(side);
    return true;
  }
  const CalibrationError& e = spec.calibration;
  const auto cam_hat = cam.with_errors(e.df, e.drho_u, e.drho_v, e.du0, e.dv0).cast<float>();
  auto controller = make(spec, to_float(w.target), cam_hat, error);
  if (!controller) return false;
  LoopConfig loop;
  if (spec.max_frame_age_s)
    loop.guard.max_age_ns = static_cast<std::uint64_t>(std::llround(*spec.max_frame_age_s * 1e9));
  w.side = std::make_unique<HostSide>(std::move(controller), loop);
  return true;
}

// The board's compute times over the periods that ran a step [ns].
EpisodeResult::BoardTiming board_timing(std::vector<std::uint64_t> ns, int overruns) {
  EpisodeResult::BoardTiming b;
  b.overruns = overruns;
  b.steps = static_cast<int>(ns.size());
  if (ns.empty()) return b;
  std::sort(ns.begin(), ns.end());
  double sum = 0.0;
  for (const std::uint64_t x : ns) sum += static_cast<double>(x);
  b.mean_ms = sum / static_cast<double>(ns.size()) * 1e-6;
  const std::size_t i99 = (99 * ns.size() + 99) / 100 - 1;  // the smallest value with 99 % at or below it
  b.p99_ms = static_cast<double>(ns[i99]) * 1e-6;
  b.max_ms = static_cast<double>(ns.back()) * 1e-6;
  return b;
}

// The smallest, median (the lower one of an even count) and largest of x.
std::optional<EpisodeResult::TemperatureRange> range_of(std::vector<double> x) {
  if (x.empty()) return std::nullopt;
  std::sort(x.begin(), x.end());
  return EpisodeResult::TemperatureRange{x.front(), x[(x.size() - 1) / 2], x.back()};
}

}  // namespace

std::optional<EpisodeResult> run_episode(const TaskSpec& spec, std::vector<TrajectorySample>* trajectory,
                                         std::string* error) {
  return run_episode(spec, ControllerFactory(make_controller), trajectory, error);
}

std::optional<EpisodeResult> run_episode(const TaskSpec& spec, const ControllerFactory& make,
                                         std::vector<TrajectorySample>* trajectory, std::string* error) {
  World w(spec);
  if (!set_up(spec, make, w, error)) return std::nullopt;
  EpisodeResult r;
  std::vector<std::uint64_t> step_ns;  // --board: the board's compute time of each period that ran a step
  int overruns = 0;
  std::vector<double> temperatures;  // MPPI on the host: each ok period's
  const int n_steps = static_cast<int>(std::lround(spec.duration_s / spec.dt));
  const double threshold = convergence_threshold(spec.scheme);
  FaultInjector faults(spec.faults, spec.seed);
  const auto period_ns = static_cast<std::uint64_t>(std::llround(spec.dt * 1e9));
  Settling settling;
  settling.hold = static_cast<int>(std::lround(spec.early_stop_hold_s / spec.dt));
  settling.deterministic_law = !is_mppi(spec.scheme) && !(spec.noise.pixel_px > 0.0 || spec.noise.point_m > 0.0);
  unsigned points_out_mask = 0;
  Vec6<double> v_last = Vec6<double>::Zero();
  for (int k = 0; k < n_steps; ++k) {
    const Pose<double> oMc = w.robot.camera_pose();
    const CameraView view = w.camera.view(oMc);
    if (!view.all_visible) {
      r.p_out = true;
      points_out_mask |= points_outside(view, w.camera.intrinsics());
      r.points_out = static_cast<int>(std::bitset<kNumPoints>(points_out_mask).count());
      if (spec.stop_on_point_out || !all_in_front(view)) break;  // the robot stops at once
    }
    r.final_feature_error = feature_error(spec.scheme, view, w.target);
    if (!r.converged && r.final_feature_error < threshold) {
      r.converged = true;
      r.convergence_time_s = k * spec.dt;
    }
    FeatureFrame<float> frame = w.camera.measure(view, static_cast<std::uint32_t>(k));
    if (!spec.stop_on_point_out) frame.visible_mask = FeatureFrame<float>::kAllVisible;  // tracked beyond the border
    if (spec.depth_scale != 1.0 && is_image_based(spec.scheme))
      for (Vec3<float>& cP : frame.cP) cP *= static_cast<float>(spec.depth_scale);  // same ray, depth off
    frame.stamp_ns = static_cast<std::uint64_t>(k) * period_ns;                     // captured now, on the loop's clock
    // The encoders are read with the frame.
    const auto ticked = w.side->period(faults.pass(frame, k * spec.dt), static_cast<std::uint64_t>(k) * period_ns,
                                       w.robot.joints(), error);
    if (!ticked) return std::nullopt;
    const LoopTick<float>& tick = *ticked;
    if (tick.compute_ns > 0) step_ns.push_back(tick.compute_ns);
    if (tick.status == Status::kOk && std::isfinite(w.side->temperature()))
      temperatures.push_back(w.side->temperature());
    overruns += tick.status == Status::kDeadlineOverrun;
    const Vec6<double> v_c = tick.command.cast<double>();
    note_command(v_c, tick.status, r);
    note_feature_path(tick, v_c, v_last, r.feature_path);
    v_last = v_c;
    const RobotStepReport rep = w.robot.step(v_c, spec.dt);
    w.side->report_applied(w.robot.applied_camera_twist().cast<float>());
    r.joint_limit_stop_steps += rep.joint_limit_stop;
    r.max_compute_ms = std::max(r.max_compute_ms, static_cast<double>(tick.compute_ns) * 1e-6);
    ++r.steps;
    if (trajectory)
      trajectory->push_back(TrajectorySample{k * spec.dt, w.robot.joints(), v_c, oMc, view.uv, r.final_feature_error,
                                             tick.status, rep.joint_limit_stop, w.side->effective_samples(),
                                             static_cast<double>(tick.compute_ns) * 1e-6});
    const bool goal = pose_at_goal(w.robot.camera_pose(), spec.oMc_desired);
    if (settling.update(r.converged, goal, rep.joint_limit_stop) && spec.early_stop && k + 1 < n_steps) {
      r.stopped_early = true;
      break;
    }
  }
  score_final_pose(w.robot.camera_pose(), spec.oMc_desired, r);
  r.temperature = range_of(std::move(temperatures));
  if (!spec.board_image.empty()) {
    r.board = board_timing(std::move(step_ns), overruns);
    r.board->link = w.side->link_faults();
  }
  return r;
}

}  // namespace mppi_vs::sim
