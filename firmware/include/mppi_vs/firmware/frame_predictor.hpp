// The controller's estimate of the four points at the start of the current
// period, for a camera whose frames arrive late, not at all, or with points
// hidden. Each period moves the estimate rigidly with the twist the robot
// executed (se3_exp); a frame captured n periods ago replaces the points it
// measured, moved through the last n executed twists; a measured point
// farther than the gate from its prediction is untracked for that period.
// MPPI servos on the estimate (mppi/controller.hpp), within the bounds of
// FramePredictionParams. With every frame current and complete the estimate
// is the frame itself, bit for bit: prediction costs nothing there.
#pragma once

#include <array>
#include <cstdint>

#include "mppi_vs/firmware/feature_frame.hpp"
#include "mppi_vs/model/pose.hpp"

namespace mppi_vs {

/// How long a controller may servo on its prediction. Each bound is in
/// seconds and is rounded to whole control periods.
struct FramePredictionParams {
  /// false: every frame is servoed as if captured this period, and a period
  /// without a complete frame stops the robot (the policy without prediction).
  bool enabled = true;
  /// Longest run of periods without a usable frame that the prediction
  /// bridges; then the robot stops [s], range [0, 1].
  float max_bridge_s = 0.2f;
  /// Longest a point is predicted while the others are measured; then the
  /// robot stops until it is measured again [s], range [0, 10].
  float max_hidden_s = 4.0f;
  /// At most this many of the four points predicted in a usable frame, range 0..2:
  /// the two others keep the interaction matrix's rank.
  int max_hidden_points = 2;
  /// A measured point farther than gate_px + gate_growth_px_per_s * (time
  /// since its last measurement) from its prediction is untracked for the
  /// period (a tracker's jump, a noise burst) [px], [px/s]; gate_px 0: no gate.
  float gate_px = 6.0f;
  float gate_growth_px_per_s = 20.0f;
  /// A point gated in this many frames in a row is taken as measured: the
  /// prediction, not the tracker, is then what is off (a depth or odometry
  /// error), range 1..50.
  int max_gated_frames = 5;
};

/// kOk, or kInvalidParameter for a value outside its range or not finite.
inline Status validate(const FramePredictionParams& p) {
  const bool ok = p.max_bridge_s >= 0.0f && p.max_bridge_s <= 1.0f && p.max_hidden_s >= 0.0f &&
                  p.max_hidden_s <= 10.0f && p.max_hidden_points >= 0 && p.max_hidden_points <= 2 &&
                  p.gate_px >= 0.0f && p.gate_px <= 1e4f && p.gate_growth_px_per_s >= 0.0f &&
                  p.gate_growth_px_per_s <= 1e4f && p.max_gated_frames >= 1 && p.max_gated_frames <= 50;
  return ok ? Status::kOk : Status::kInvalidParameter;  // a NaN fails every comparison
}

/// What the estimate of the current period is made of.
struct PredictionReport {
  Status frame = Status::kOk;        ///< why no frame was used this period (kOk: one was)
  std::uint8_t frame_age = 0;        ///< periods between the used frame's capture and now
  std::uint8_t predicted_mask = 0;   ///< bit i: point i is a prediction this period
  std::uint8_t gated_mask = 0;       ///< bit i: point i was measured but failed the gate
  std::uint8_t periods_bridged = 0;  ///< consecutive periods without a usable frame (0: a frame was used)
};

/// History: the capacity of the twist history in periods; a frame at most
/// History - 1 periods old is moved to now, an older one is refused.
template <int History = 16>
class FramePredictor {
  static_assert(History >= 2 && History <= 255, "the age is reported in a byte");

 public:
  static constexpr int kHistory = History;

  /// dt: the control period [s]; lift_with_estimate: lift the pixels to 3D
  /// with the controller's depth estimate (IBVS), else with the frame's depths.
  Status configure(const FramePredictionParams& p, const CameraIntrinsics<float>& cam_hat, float dt,
                   bool lift_with_estimate) {
    configured_ = false;
    // dt in [0.1 ms, 1 s]: the period in whole nanoseconds, the bounds in whole periods.
    if (validate(p) != Status::kOk || !cam_hat.valid() || !(dt >= 1e-4f) || !(dt <= 1.0f))
      return Status::kInvalidParameter;
    params_ = p;
    cam_ = cam_hat;
    dt_ = dt;
    dt_ns_ = static_cast<std::uint64_t>(dmath::detail::round_to_int(dt * 1e9f));  // dt <= 1 s: fits
    max_bridge_ = periods(p.max_bridge_s);
    max_hidden_ = periods(p.max_hidden_s);
    lift_with_estimate_ = lift_with_estimate;
    configured_ = true;
    return Status::kOk;
  }

  /// Starts from a complete, validated frame; Z: the depths to lift with.
  void reset(const FeatureFrame<float>& first, const std::array<float, kNumPoints>& Z) {
    est_ = first;
    est_.visible_mask = FeatureFrame<float>::kAllVisible;
    for (int i = 0; i < kNumPoints; ++i) {
      lifted_[i] = lift(first, i, Z);
      hidden_[i] = 0;
      gated_run_[i] = 0;
    }
    // The robot stood still before the start: a frame captured then is
    // moved through rest periods.
    for (Entry& e : history_) e = Entry{Pose<float>::identity(), Z};
    since_frame_ = 0;
    report_ = {};
  }

  /// A period passed with the executed twist v [m/s, rad/s] (a non-finite
  /// component counts as zero, as in the rollouts); Z_start: the depths to
  /// lift with at that period's start (IBVS: the estimate).
  void advance(const Vec6<float>& v, const std::array<float, kNumPoints>& Z_start) {
    Entry& e = history_[static_cast<std::size_t>(head_)];
    Vec6<float> twist;
    for (int j = 0; j < 6; ++j) twist(j) = dmath::is_finite(v(j)) ? v(j) : 0.0f;
    e.cMc_prev = se3_exp(twist, dt_).inverse();
    e.Z = Z_start;
    head_ = (head_ + 1) % kHistory;
    move(e.cMc_prev);
    saturating_increment(since_frame_);
    for (int& h : hidden_) saturating_increment(h);
  }

  /// Periods between a capture at stamp_ns and now_ns [ns], rounded to the
  /// nearest (so the loop's clock may run up to half a period from the
  /// period's start without changing a bit); -1 if older than the history,
  /// 0 if now is before the capture (the guard bounds how far).
  int age_periods(std::uint64_t stamp_ns, std::uint64_t now_ns) const {
    if (now_ns < stamp_ns) return 0;
    const std::uint64_t n = (now_ns - stamp_ns + dt_ns_ / 2) / dt_ns_;
    return n < static_cast<std::uint64_t>(kHistory) ? static_cast<int>(n) : -1;
  }

  /// A frame that passed the guard, captured age periods ago (0: this
  /// period); Z_now: the depths to lift with now. kOk: the estimate is usable;
  /// kFrameTooOld (older than the history), kFeatureLost (too few points
  /// measured): the frame is not used, and the caller bridges the period.
  Status correct(const FeatureFrame<float>& f, int age, const std::array<float, kNumPoints>& Z_now) {
    if (age < 0 || age >= kHistory) return Status::kFrameTooOld;
    std::uint32_t accepted = 0;
    std::array<Vec2<float>, kNumPoints> uv{};
    std::array<Vec3<float>, kNumPoints> cP{}, lifted{};
    const std::array<float, kNumPoints>& Z_capture = age == 0 ? Z_now : entry(age).Z;
    for (int i = 0; i < kNumPoints; ++i) {
      if ((f.visible_mask & (1u << i)) == 0u) continue;
      uv[i] = f.uv[i];
      cP[i] = f.cP[i];
      lifted[i] = lift(f, i, Z_capture);
      if (age > 0) {
        for (int k = age; k >= 1; --k) {
          const Pose<float>& M = entry(k).cMc_prev;
          cP[i] = M.apply(cP[i]);
          lifted[i] = M.apply(lifted[i]);
        }
        if (!(lifted[i](2) > 0.0f)) continue;  // moved behind the camera: not a usable measurement
        uv[i] = cam_.project(lifted[i]);
      }
      if (!passes_gate(i, uv[i])) {
        report_.gated_mask |= static_cast<std::uint8_t>(1u << i);
        if (gated_run_[i] < params_.max_gated_frames) ++gated_run_[i];
        continue;
      }
      gated_run_[i] = 0;
      accepted |= 1u << i;
    }
    const int n_accepted = popcount4(accepted);
    if (kNumPoints - n_accepted > params_.max_hidden_points) return Status::kFeatureLost;
    for (int i = 0; i < kNumPoints; ++i) {
      if ((accepted & (1u << i)) == 0u) continue;
      est_.uv[i] = uv[i];
      est_.cP[i] = cP[i];
      lifted_[i] = lifted[i];
      hidden_[i] = 0;
    }
    if (accepted == FeatureFrame<float>::kAllVisible) {
      est_.cMo = f.cMo;  // a pose estimate needs all four points
      for (int k = age; k >= 1; --k) est_.cMo = entry(k).cMc_prev * est_.cMo;
    }
    est_.sequence = f.sequence;
    est_.stamp_ns = f.stamp_ns;
    since_frame_ = 0;
    report_.frame_age = static_cast<std::uint8_t>(age);
    report_.predicted_mask = static_cast<std::uint8_t>(~accepted & FeatureFrame<float>::kAllVisible);
    return usable(Status::kFeatureLost);
  }

  /// No usable frame this period (why: the sensor's or the guard's status).
  /// kOk while the prediction bridges the gap, why once it has lasted longer
  /// than max_bridge_s, kFeatureLost once a point was hidden too long.
  Status bridge(Status why) {
    report_.frame = why;
    report_.frame_age = 0;
    report_.predicted_mask = static_cast<std::uint8_t>(FeatureFrame<float>::kAllVisible);
    report_.periods_bridged = static_cast<std::uint8_t>(since_frame_ < 255 ? since_frame_ : 255);
    if (since_frame_ > max_bridge_) return why;
    return usable(why);
  }

  /// Starts a period's report: called before correct() or bridge() (the
  /// gated points of a frame that correct() refused stay in it).
  void begin_period() { report_ = {}; }

  /// The four points now, as a complete frame.
  const FeatureFrame<float>& estimate() const { return est_; }
  const PredictionReport& report() const { return report_; }
  const FramePredictionParams& params() const { return params_; }
  bool configured() const { return configured_; }

 private:
  struct Entry {
    Pose<float> cMc_prev;  ///< the period's motion: the camera at its start, seen from its end
    std::array<float, kNumPoints> Z{};
  };

  int periods(float s) const { return dmath::detail::round_to_int(s / dt_); }  // <= 10 s / 0.1 ms
  static void saturating_increment(int& n) {
    if (n < (1 << 30)) ++n;
  }
  static int popcount4(std::uint32_t m) {
    return static_cast<int>((m & 1u) + ((m >> 1) & 1u) + ((m >> 2) & 1u) + ((m >> 3) & 1u));
  }

  // The period k periods back (1: the last one), k in 1..kHistory - 1.
  const Entry& entry(int k) const { return history_[static_cast<std::size_t>((head_ - k + kHistory) % kHistory)]; }

  Vec3<float> lift(const FeatureFrame<float>& f, int i, const std::array<float, kNumPoints>& Z) const {
    const float z = lift_with_estimate_ ? Z[static_cast<std::size_t>(i)] : f.cP[static_cast<std::size_t>(i)](2);
    const Vec2<float> xy = cam_.normalized_from_pixel(f.uv[static_cast<std::size_t>(i)]);
    return Vec3<float>(xy(0) * z, xy(1) * z, z);
  }

  void move(const Pose<float>& M) {
    for (int i = 0; i < kNumPoints; ++i) {
      const auto s = static_cast<std::size_t>(i);
      est_.cP[s] = M.apply(est_.cP[s]);
      lifted_[s] = M.apply(lifted_[s]);
      if (lifted_[s](2) > 0.0f) est_.uv[s] = cam_.project(lifted_[s]);
    }
    est_.cMo = M * est_.cMo;
  }

  // Within the gate of point i's prediction; a point whose prediction has
  // expired (hidden too long, or no frame for too long) is taken as measured.
  bool passes_gate(int i, const Vec2<float>& uv) const {
    const auto s = static_cast<std::size_t>(i);
    const int h = hidden_[s];
    if (params_.gate_px <= 0.0f || h > max_hidden_ || since_frame_ > max_bridge_ ||
        gated_run_[s] >= params_.max_gated_frames)
      return true;
    const float r = params_.gate_px + params_.gate_growth_px_per_s * static_cast<float>(h) * dt_;
    return (uv - est_.uv[s]).squaredNorm() <= r * r;
  }

  // kOk if every point is measured or predicted within its bound, and in
  // front of the camera both as lifted and as moved from the frame's depths.
  Status usable(Status why) const {
    for (int i = 0; i < kNumPoints; ++i) {
      const auto s = static_cast<std::size_t>(i);
      if (hidden_[s] > max_hidden_) return Status::kFeatureLost;
      if (!(lifted_[s](2) > 0.0f) || !(est_.cP[s](2) > 0.0f) || !all_finite(est_.uv[s]))
        return why == Status::kOk ? Status::kFeatureLost : why;
    }
    return Status::kOk;
  }

  FramePredictionParams params_;
  CameraIntrinsics<float> cam_;
  float dt_ = 0.02f;
  std::uint64_t dt_ns_ = 20'000'000;
  int max_bridge_ = 0, max_hidden_ = 0;
  bool lift_with_estimate_ = true;
  bool configured_ = false;

  FeatureFrame<float> est_;
  std::array<Vec3<float>, kNumPoints> lifted_{};  ///< the points behind est_.uv, lifted with the depths [m]
  std::array<int, kNumPoints> hidden_{};          ///< periods since each point was last measured
  std::array<int, kNumPoints> gated_run_{};       ///< frames in a row each point was gated
  int since_frame_ = 0;                           ///< periods since the last usable frame
  std::array<Entry, kHistory> history_{};
  int head_ = 0;
  PredictionReport report_;
};

}  // namespace mppi_vs
