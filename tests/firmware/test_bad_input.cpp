// Bad input at the firmware boundary, through the control loop that ships:
// every case gets its own status, a finite command within the bounds (zero),
// and the loop recovers when good frames return. Then the deadline: with an
// injected slow clock the step overruns, keeps the period and commands the
// documented fallback.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mppi_vs/firmware/classical.hpp"
#include "mppi_vs/firmware/control_loop.hpp"
#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/firmware/mppi/pbvs_model.hpp"
#include "mppi_vs/model/afma6.hpp"
#include "mppi_vs/model/scene.hpp"
#include "mppi_vs/platform/ports.hpp"
#include "test_support.hpp"

using namespace mppi_vs;
using namespace mppi_vs::mppi;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
const Pose<double> kStart = pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15);

// A clock the test drives: each read advances it by step_ns.
struct StepClock {
  std::uint64_t t = 1'000'000'000;
  std::uint64_t step_ns = 1000;
  std::uint64_t reads = 0;
  std::uint64_t now_ns() {
    ++reads;
    return t += step_ns;
  }
};

using Controller = MppiController<IbvsModel, 32, 20>;
using Loop = ControlLoop<float, Controller, StepClock, platform::MailboxFeatureSensor<float>,
                         platform::LatchVelocityActuator<float>>;

IbvsModel model() {
  return make_ibvs_model(test::target_at(paper_desired_pose_1<double>()), CameraIntrinsics<float>::paper());
}

MppiParams bounded_params() {
  MppiParams p;
  p.set_bounds(0.5f, 0.3f);
  return p;
}

// The rig: controller, ports and loop, and a sequence counter for frames.
template <class C>
struct RigOf {
  C controller;
  StepClock clock;
  platform::MailboxFeatureSensor<float> sensor;
  platform::LatchVelocityActuator<float> actuator;
  ControlLoop<float, C, StepClock, platform::MailboxFeatureSensor<float>, platform::LatchVelocityActuator<float>> loop{
      controller, clock, sensor, actuator};
  std::uint32_t sequence = 0;

  FeatureFrame<float> good_frame() {
    FeatureFrame<float> f = test::frame_at(kStart);
    f.sequence = ++sequence;
    f.stamp_ns = clock.t;
    return f;
  }
  LoopTick<float> tick_with(const FeatureFrame<float>& f) {
    sensor.post(f);
    return loop.tick();
  }
};
using Rig = RigOf<Controller>;

bool finite_within_bounds(const Vec6<float>& v) {
  for (int j = 0; j < 6; ++j)
    if (!std::isfinite(v(j)) || std::abs(v(j)) > (j < 3 ? 0.5f : 0.3f)) return false;
  return true;
}

struct FrameCase {
  const char* name;
  void (*spoil)(FeatureFrame<float>& f, std::uint64_t now_ns, std::uint32_t last_sequence);
  Status want;
};

const FrameCase kFrameCases[] = {
    {"NaN u", [](auto& f, auto, auto) { f.uv[0](0) = kNaN; }, Status::kNonFiniteInput},
    {"NaN v", [](auto& f, auto, auto) { f.uv[3](1) = kNaN; }, Status::kNonFiniteInput},
    {"+inf u", [](auto& f, auto, auto) { f.uv[1](0) = kInf; }, Status::kNonFiniteInput},
    {"-inf v", [](auto& f, auto, auto) { f.uv[2](1) = -kInf; }, Status::kNonFiniteInput},
    {"NaN X", [](auto& f, auto, auto) { f.cP[1](0) = kNaN; }, Status::kNonFiniteInput},
    {"inf Z", [](auto& f, auto, auto) { f.cP[2](2) = kInf; }, Status::kNonFiniteInput},
    {"NaN Z", [](auto& f, auto, auto) { f.cP[0](2) = kNaN; }, Status::kNonFiniteInput},
    {"NaN in cMo rotation", [](auto& f, auto, auto) { f.cMo.R(1, 2) = kNaN; }, Status::kNonFiniteInput},
    {"inf in cMo translation", [](auto& f, auto, auto) { f.cMo.t(0) = kInf; }, Status::kNonFiniteInput},
    {"zero depth", [](auto& f, auto, auto) { f.cP[3](2) = 0.0f; }, Status::kInvalidDepth},
    {"negative depth", [](auto& f, auto, auto) { f.cP[1](2) = -0.7f; }, Status::kInvalidDepth},
    {"point 1 lost", [](auto& f, auto, auto) { f.visible_mask = 0xEu; }, Status::kFeatureLost},
    {"point 4 lost", [](auto& f, auto, auto) { f.visible_mask = 0x7u; }, Status::kFeatureLost},
    {"all lost", [](auto& f, auto, auto) { f.visible_mask = 0u; }, Status::kFeatureLost},
    {"far left", [](auto& f, auto, auto) { f.uv[0](0) = -5000.0f; }, Status::kPointOutOfImage},
    {"far right", [](auto& f, auto, auto) { f.uv[1](0) = 1e6f; }, Status::kPointOutOfImage},
    {"far below", [](auto& f, auto, auto) { f.uv[2](1) = 3000.0f; }, Status::kPointOutOfImage},
    {"stale frame", [](auto& f, auto, std::uint32_t last) { f.sequence = last; }, Status::kStaleFrame},
    {"frame 0.5 s old", [](auto& f, std::uint64_t now, auto) { f.stamp_ns = now - 500'000'000; }, Status::kFrameTooOld},
    {"frame from the future", [](auto& f, std::uint64_t now, auto) { f.stamp_ns = now + 50'000'000; },
     Status::kBadTimestamp},
};

}  // namespace

// Without prediction: the policy of the classical laws.
TEST(BadInput, EveryFrameCaseHasItsStatusASafeCommandAndRecovery) {
  Rig rig;
  FramePredictionParams off;
  off.enabled = false;
  ASSERT_EQ(rig.controller.configure(bounded_params(), model(), CameraIntrinsics<float>::paper(), off), Status::kOk);
  ASSERT_EQ(rig.tick_with(rig.good_frame()).status, Status::kOk);
  for (const FrameCase& c : kFrameCases) {
    for (int k = 0; k < 3; ++k) ASSERT_EQ(rig.tick_with(rig.good_frame()).status, Status::kOk) << c.name;
    ASSERT_GT(rig.actuator.last().norm(), 0.0f);  // moving, so a zero command below means something
    FeatureFrame<float> bad = rig.good_frame();
    c.spoil(bad, rig.clock.t, rig.sequence - 1);
    const LoopTick<float> tick = rig.tick_with(bad);
    EXPECT_EQ(tick.status, c.want) << c.name;
    EXPECT_EQ(rig.actuator.last().norm(), 0.0f) << c.name;
    EXPECT_TRUE(finite_within_bounds(tick.command)) << c.name;
    const LoopTick<float> back = rig.tick_with(rig.good_frame());  // good frames return
    EXPECT_EQ(back.status, Status::kOk) << c.name;
    EXPECT_TRUE(finite_within_bounds(back.command)) << c.name;
    EXPECT_GT(back.command.norm(), 0.0f) << c.name;
  }
  // No frame at all this period.
  EXPECT_EQ(rig.loop.tick().status, Status::kNoFrame);
  EXPECT_EQ(rig.actuator.last().norm(), 0.0f);
  EXPECT_EQ(rig.tick_with(rig.good_frame()).status, Status::kOk);
}

// With prediction (the default): a bad frame is not used, for its cause, and
// the period servos on the prediction, finite and within the bounds; a run of
// bad frames longer than the bridge (0.2 s, 10 periods) stops the robot with
// that cause, and a good frame restarts it. A hidden point is predicted.
TEST(BadInput, WithPredictionABadFrameIsBridgedForItsCauseThenStops) {
  for (const FrameCase& c : kFrameCases) {
    Rig rig;
    // The frames show a robot at rest: its odometry says so, or the prediction would leave them.
    const auto tick_with = [&rig](const FeatureFrame<float>& f) {
      rig.actuator.report_applied(Vec6<float>::Zero());
      return rig.tick_with(f);
    };
    ASSERT_EQ(rig.controller.configure(bounded_params(), model(), CameraIntrinsics<float>::paper()), Status::kOk);
    for (int k = 0; k < 4; ++k) ASSERT_EQ(tick_with(rig.good_frame()).status, Status::kOk) << c.name;
    const std::uint32_t last_good = rig.sequence;
    const int bridge = 10;
    for (int k = 1; k <= bridge + 1; ++k) {
      FeatureFrame<float> bad = rig.good_frame();
      c.spoil(bad, rig.clock.t, last_good);
      const LoopTick<float> tick = tick_with(bad);
      EXPECT_TRUE(finite_within_bounds(tick.command)) << c.name;
      const bool hidden = c.want == Status::kFeatureLost && bad.visible_mask != 0u;
      if (hidden) {  // one point hidden: measured three, predicted one, every period
        EXPECT_EQ(tick.status, Status::kOk) << c.name;
        EXPECT_EQ(tick.frame_status, Status::kOk) << c.name;
        EXPECT_EQ(tick.prediction.predicted_mask, ~bad.visible_mask & 0xFu) << c.name;
        EXPECT_GT(tick.command.norm(), 0.0f) << c.name;
        continue;
      }
      EXPECT_EQ(tick.frame_status, c.want) << c.name << " period " << k;
      EXPECT_EQ(tick.prediction.periods_bridged, std::min(k, 255)) << c.name;
      if (k <= bridge) {
        EXPECT_EQ(tick.status, Status::kOk) << c.name << " period " << k;
        EXPECT_GT(tick.command.norm(), 0.0f) << c.name << " period " << k;
      } else {
        EXPECT_EQ(tick.status, c.want) << c.name;
        EXPECT_EQ(rig.actuator.last().norm(), 0.0f) << c.name;
      }
    }
    const LoopTick<float> back = tick_with(rig.good_frame());
    EXPECT_EQ(back.status, Status::kOk) << c.name;
    EXPECT_EQ(back.frame_status, Status::kOk) << c.name;
    EXPECT_EQ(back.prediction.predicted_mask, 0u) << c.name;
    EXPECT_GT(back.command.norm(), 0.0f) << c.name;
  }
}

TEST(BadInput, EveryParameterCaseHasItsStatusAndAZeroCommand) {
  struct ParamCase {
    const char* name;
    void (*spoil)(MppiParams&);
    Status want;
  };
  const ParamCase cases[] = {
      {"lambda 0", [](MppiParams& p) { p.lambda = 0.0f; }, Status::kInvalidTemperature},
      {"lambda < 0", [](MppiParams& p) { p.lambda = -100.0f; }, Status::kInvalidTemperature},
      {"lambda NaN", [](MppiParams& p) { p.lambda = kNaN; }, Status::kInvalidTemperature},
      {"lambda inf", [](MppiParams& p) { p.lambda = kInf; }, Status::kInvalidTemperature},
      {"variance 0", [](MppiParams& p) { p.sigma2(0) = 0.0f; }, Status::kInvalidVariance},
      {"variance < 0", [](MppiParams& p) { p.sigma2(4) = -1e-4f; }, Status::kInvalidVariance},
      {"variance NaN", [](MppiParams& p) { p.sigma2(2) = kNaN; }, Status::kInvalidVariance},
      {"cost variance < 0", [](MppiParams& p) { p.cost_sigma2(3) = -0.02f; }, Status::kInvalidVariance},
      {"v_min > v_max", [](MppiParams& p) { p.u_min(1) = 0.3f, p.u_max(1) = 0.2f; }, Status::kInvalidBounds},
      {"w_max < 0", [](MppiParams& p) { p.u_max(5) = -0.1f; }, Status::kInvalidBounds},
      {"bound NaN", [](MppiParams& p) { p.u_min(0) = kNaN; }, Status::kInvalidBounds},
      {"dt 0", [](MppiParams& p) { p.dt = 0.0f; }, Status::kInvalidParameter},
      {"nu < 1", [](MppiParams& p) { p.nu = 0.5f; }, Status::kInvalidParameter},
  };
  for (const ParamCase& c : cases) {
    Rig rig;
    MppiParams p = bounded_params();
    c.spoil(p);
    EXPECT_EQ(rig.controller.configure(p, model(), CameraIntrinsics<float>::paper()), c.want) << c.name;
    const LoopTick<float> tick = rig.tick_with(rig.good_frame());
    EXPECT_NE(tick.status, Status::kOk) << c.name;
    EXPECT_EQ(tick.command.norm(), 0.0f) << c.name;
    // Good parameters: the same rig starts servoing.
    ASSERT_EQ(rig.controller.configure(bounded_params(), model(), CameraIntrinsics<float>::paper()), Status::kOk);
    EXPECT_EQ(rig.tick_with(rig.good_frame()).status, Status::kOk) << c.name;
  }
}

// The depth estimate through the loop: a robot that reports an absurd or a
// non-finite executed twist (odometry, LatchVelocityActuator::report_applied)
// spoils the MPPI-IBVS controller's depth estimate. That period gets
// kInvalidDepth and a zero command; the next one restarts the controller from
// its (good) frame and servos again. Before, a NaN estimate refused every
// later step with kNonFiniteInput, for good.
TEST(BadInput, ADepthEstimateGoneBadGivesInvalidDepthThenTheLoopRestarts) {
  Vec6<float> retreat = Vec6<float>::Zero(), nan = Vec6<float>::Zero();
  retreat(2) = 200.0f;  // v_z 200 m/s for one 20 ms period: the depths drop by 4 m
  nan(4) = kNaN;
  for (const Vec6<float>& twist : {retreat, nan}) {
    Rig rig;
    ASSERT_EQ(rig.controller.configure(bounded_params(), model(), CameraIntrinsics<float>::paper()), Status::kOk);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(rig.tick_with(rig.good_frame()).status, Status::kOk);
    rig.actuator.report_applied(twist);
    const LoopTick<float> bad = rig.tick_with(rig.good_frame());
    EXPECT_EQ(bad.status, Status::kInvalidDepth);
    EXPECT_EQ(rig.actuator.last().norm(), 0.0f);
    const LoopTick<float> back = rig.tick_with(rig.good_frame());
    EXPECT_EQ(back.status, Status::kOk);
    EXPECT_TRUE(finite_within_bounds(back.command));
    EXPECT_GT(back.command.norm(), 0.0f);
    EXPECT_TRUE(rig.controller.depth().valid());
  }
}

// Whatever a controller returns, the loop never sends a non-finite twist:
// a controller that says kOk with a NaN or infinite command gets zero sent
// and kNonFiniteInput; the same for its fallback on kDeadlineOverrun.
TEST(BadInput, TheLoopNeverSendsANonFiniteCommand) {
  struct LyingController {
    Vec6<float> command = Vec6<float>::Zero();
    Status status = Status::kOk;
    Status reset(const FeatureFrame<float>&) { return Status::kOk; }
    Status step(const FeatureFrame<float>&, Vec6<float>& v, const Deadline&) {
      v = command;
      return status;
    }
    void observe_applied_twist(const Vec6<float>&) {}
  };
  RigOf<LyingController> rig;
  const auto tick = [&rig] { return rig.tick_with(rig.good_frame()); };
  for (const Status s : {Status::kOk, Status::kDeadlineOverrun})
    for (const float bad : {kNaN, kInf, -kInf}) {
      rig.controller.command = Vec6<float>::Constant(0.01f);
      rig.controller.status = Status::kOk;
      ASSERT_EQ(tick().status, Status::kOk);
      ASSERT_GT(rig.actuator.last().norm(), 0.0f);
      rig.controller.command(3) = bad;
      rig.controller.status = s;
      const LoopTick<float> t = tick();
      EXPECT_EQ(t.status, Status::kNonFiniteInput) << to_string(s) << " " << bad;
      EXPECT_EQ(t.command.norm(), 0.0f);
      EXPECT_EQ(rig.actuator.last().norm(), 0.0f);
    }
}

// The joints through the loop's encoder port (MppiController::observe_joints):
// no reading, or a non-finite one with the joint-limit term on, gets its
// status and a zero command that period, and the next good reading recovers.
// With the term off a non-finite reading is not used at all.
struct JointRig {
  using JointLoop = ControlLoop<float, Controller, StepClock, platform::MailboxFeatureSensor<float>,
                                platform::LatchVelocityActuator<float>, platform::MailboxJointEncoder>;
  Controller controller;
  StepClock clock;
  platform::MailboxFeatureSensor<float> sensor;
  platform::LatchVelocityActuator<float> actuator;
  platform::MailboxJointEncoder encoder;
  JointLoop loop{controller, clock, sensor, actuator, encoder};
  std::uint32_t sequence = 0;

  LoopTick<float> tick_with(const afma6::Joints<double>* q) {
    if (q) encoder.post(*q);
    FeatureFrame<float> f = test::frame_at(kStart);
    f.sequence = ++sequence;
    f.stamp_ns = clock.t;
    sensor.post(f);
    return loop.tick();
  }
};

TEST(BadInput, JointReadingsThroughTheEncoderPortGiveTheirStatusAndAZeroCommand) {
  const auto limits = afma6::JointLimits<double>::legacy();
  const afma6::Joints<double> q_mid = 0.5 * (limits.q_min + limits.q_max);
  afma6::Joints<double> q_nan = q_mid, q_far = q_mid;
  q_nan(3) = std::numeric_limits<double>::quiet_NaN();
  q_far(0) = limits.q_max(0) + 0.2;  // 0.2 m past the x limit: no robot is there
  for (const bool on : {true, false}) {
    JointRig rig;
    IbvsModel m = model();
    m.joints.enabled = on;
    m.joints.set_bounds(limits, 0.02);
    ASSERT_EQ(rig.controller.configure(bounded_params(), m, CameraIntrinsics<float>::paper()), Status::kOk);
    LoopTick<float> tick = rig.tick_with(nullptr);  // the encoders have said nothing yet
    EXPECT_EQ(tick.status, Status::kNoJointReading) << on;
    EXPECT_EQ(rig.actuator.last().norm(), 0.0f) << on;
    for (int k = 0; k < 2; ++k) ASSERT_EQ(rig.tick_with(&q_mid).status, Status::kOk) << on;
    ASSERT_GT(rig.actuator.last().norm(), 0.0f) << on;
    // A driver that stops posting: the last reading is not served again.
    EXPECT_EQ(rig.tick_with(nullptr).status, Status::kNoJointReading) << on;
    EXPECT_EQ(rig.actuator.last().norm(), 0.0f) << on;
    for (const auto* bad : {&q_nan, &q_far}) {
      ASSERT_EQ(rig.tick_with(&q_mid).status, Status::kOk) << on;
      ASSERT_GT(rig.actuator.last().norm(), 0.0f) << on;
      tick = rig.tick_with(bad);
      const Status want = bad == &q_nan ? Status::kNonFiniteInput : Status::kJointOutOfRange;
      EXPECT_EQ(tick.status, on ? want : Status::kOk) << on;
      EXPECT_EQ(rig.actuator.last().norm() == 0.0f, on) << on;
    }
    tick = rig.tick_with(&q_mid);
    EXPECT_EQ(tick.status, Status::kOk) << on;
    EXPECT_TRUE(finite_within_bounds(tick.command)) << on;
    EXPECT_GT(tick.command.norm(), 0.0f) << on;
  }
}

// Without the loop: with the term on, a step before any joint reading, or
// after a refused one, is refused with a zero command; off, no reading is needed.
TEST(BadInput, JointTermStepsNeedAGoodJointReading) {
  const auto limits = afma6::JointLimits<double>::legacy();
  const afma6::Joints<double> q_mid = 0.5 * (limits.q_min + limits.q_max);
  afma6::Joints<double> q_inf = q_mid;
  q_inf(1) = std::numeric_limits<double>::infinity();
  for (const bool on : {true, false}) {
    Controller c;
    IbvsModel m = model();
    m.joints.enabled = on;
    m.joints.set_bounds(limits, 0.02);
    ASSERT_EQ(c.configure(bounded_params(), m, CameraIntrinsics<float>::paper()), Status::kOk);
    const FeatureFrame<float> f = test::frame_at(kStart);
    ASSERT_EQ(c.reset(f), Status::kOk);
    Vec6<float> v = Vec6<float>::Constant(1.0f);
    EXPECT_EQ(c.step(f, v), on ? Status::kNonFiniteInput : Status::kOk) << on;  // no reading yet
    EXPECT_EQ(v.norm() == 0.0f, on) << on;
    ASSERT_EQ(c.observe_joints(q_mid), Status::kOk);
    ASSERT_EQ(c.step(f, v), Status::kOk) << on;
    EXPECT_GT(v.norm(), 0.0f) << on;
    EXPECT_EQ(c.observe_joints(q_inf), on ? Status::kNonFiniteInput : Status::kOk);
    EXPECT_EQ(c.step(f, v), on ? Status::kNonFiniteInput : Status::kOk) << on;
    EXPECT_EQ(v.norm() == 0.0f, on) << on;
  }
}

// A model without the joint-limit term (here MPPI-PBVS, eq. 17) ignores the
// encoder port's readings, even a NaN one, so that one control loop serves
// every scheme: kOk, and the same command as with no reading at all.
TEST(BadInput, ModelsWithoutTheJointTermIgnoreJointReadings) {
  using PbvsController = MppiController<PbvsModel<PbvsVisibility::kEq17>, 32, 20>;
  const auto cam = CameraIntrinsics<float>::paper();
  PbvsModel<PbvsVisibility::kEq17> m;
  m.set_target(test::target_at(paper_desired_pose_1<double>()), cam);
  MppiParams p;
  p.lambda = 1e-3f;  // Table I for MPPI-PBVS
  PbvsController plain, read;
  ASSERT_EQ(plain.configure(p, m, cam), Status::kOk);
  ASSERT_EQ(read.configure(p, m, cam), Status::kOk);
  const FeatureFrame<float> f = test::frame_at(kStart);
  ASSERT_EQ(plain.reset(f), Status::kOk);
  ASSERT_EQ(read.reset(f), Status::kOk);
  EXPECT_EQ(read.observe_joints(afma6::Joints<double>::Constant(std::numeric_limits<double>::quiet_NaN())),
            Status::kOk);
  Vec6<float> v_plain, v_read;
  ASSERT_EQ(plain.step(f, v_plain), Status::kOk);
  ASSERT_EQ(read.step(f, v_read), Status::kOk);
  EXPECT_GT(v_plain.norm(), 0.0f);
  EXPECT_EQ(v_read, v_plain);
}

TEST(Deadline, SlowClockGivesTheShiftedPlanThenZeroAndKeepsThePeriod) {
  Rig rig;
  LoopConfig config;
  config.budget_ns = 5'000'000;  // 5 ms of the 20 ms period
  config.max_fallback_periods = 2;
  Loop loop(rig.controller, rig.clock, rig.sensor, rig.actuator, config);
  ASSERT_EQ(rig.controller.configure(bounded_params(), model(), CameraIntrinsics<float>::paper()), Status::kOk);
  for (int k = 0; k < 5; ++k) {  // a fast clock: 1 us per read, well inside the budget
    rig.sensor.post(rig.good_frame());
    ASSERT_EQ(loop.tick().status, Status::kOk);
  }
  rig.clock.step_ns = 2'000'000;  // now every read costs 2 ms: the budget ends after two blocks
  for (int k = 0; k < 3; ++k) {
    Vec6<float> plan;  // what the controller planned last period for this one
    for (int j = 0; j < 6; ++j) plan(j) = rig.controller.core().control(0, j);
    const std::uint64_t reads_before = rig.clock.reads;
    rig.sensor.post(rig.good_frame());
    const LoopTick<float> tick = loop.tick();
    EXPECT_EQ(tick.status, Status::kDeadlineOverrun);
    // The period is kept: a handful of clock reads (at most one per block),
    // so the step returned within a few ms of the budget, not after all 2 x 2 blocks.
    EXPECT_LE(rig.clock.reads - reads_before, 8u);
    EXPECT_LE(tick.compute_ns, config.budget_ns + 2 * rig.clock.step_ns);
    if (k < config.max_fallback_periods) {
      EXPECT_EQ(tick.command, plan) << k;  // the documented fallback
      EXPECT_GT(tick.command.norm(), 0.0f);
    } else {
      EXPECT_EQ(tick.command.norm(), 0.0f);  // too many overruns in a row: stop
    }
    EXPECT_TRUE(finite_within_bounds(tick.command));
  }
  rig.clock.step_ns = 1000;  // fast again: normal steps resume
  rig.sensor.post(rig.good_frame());
  EXPECT_EQ(loop.tick().status, Status::kOk);
}
