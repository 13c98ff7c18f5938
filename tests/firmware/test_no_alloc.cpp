// The firmware allocates nothing during a control step.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "mppi_vs/firmware/classical.hpp"
#include "mppi_vs/firmware/control_loop.hpp"
#include "mppi_vs/platform/ports.hpp"
#include "test_support.hpp"

using namespace mppi_vs;

namespace {
struct FakeClock {
  std::uint64_t t = 0;
  std::uint64_t now_ns() { return t += 1000; }
};

template <class Law>
void expect_no_allocation_in_steps(InteractionCase c) {
  ClassicalParams<float> p;
  p.l_case = c;
  Law law;
  ASSERT_EQ(law.configure(p, test::target_at(paper_desired_pose_1<double>())), Status::kOk);
  const auto f = test::frame_at(pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15));
  ASSERT_EQ(law.reset(f), Status::kOk);
  Vec6<float> v;
  const std::size_t before = test::allocation_count();
  for (int k = 0; k < 50; ++k) {
    ASSERT_EQ(law.step(f, v), Status::kOk);
    law.observe_applied_twist(v);
  }
  EXPECT_EQ(test::allocation_count() - before, 0u);
}
}  // namespace

TEST(NoAllocation, CounterSeesAllocations) {
  const std::size_t before = test::allocation_count();
  // Through a volatile function pointer, so the compiler cannot elide it.
  void* (*volatile allocate)(std::size_t) = &::operator new;
  void (*volatile release)(void*) = &::operator delete;
  release(allocate(16));
  EXPECT_EQ(test::allocation_count() - before, 1u);  // the counter itself works
}

TEST(NoAllocation, ClassicalControlSteps) {
  for (int c = 0; c < 4; ++c) expect_no_allocation_in_steps<ClassicalIbvs<float>>(static_cast<InteractionCase>(c));
  expect_no_allocation_in_steps<Classical3dvs<float>>(InteractionCase::kCurrent);
  expect_no_allocation_in_steps<ClassicalPbvs<float>>(InteractionCase::kCurrent);
}

TEST(NoAllocation, ControlLoopTick) {
  ClassicalIbvs<float> law;
  ASSERT_EQ(law.configure({}, test::target_at(paper_desired_pose_1<double>())), Status::kOk);
  FakeClock clock;
  platform::MailboxFeatureSensor<float> sensor;
  platform::LatchVelocityActuator<float> actuator;
  ControlLoop<float, ClassicalIbvs<float>, FakeClock, platform::MailboxFeatureSensor<float>,
              platform::LatchVelocityActuator<float>>
      loop(law, clock, sensor, actuator);
  const auto f = test::frame_at(pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15));
  const std::size_t before = test::allocation_count();
  for (int k = 0; k < 20; ++k) {
    FeatureFrame<float> fk = f;
    fk.sequence = static_cast<std::uint32_t>(k);  // a new frame each period
    fk.stamp_ns = clock.t;
    sensor.post(fk);
    ASSERT_EQ(loop.tick().status, Status::kOk);
  }
  EXPECT_EQ(loop.tick().status, Status::kNoFrame);  // no new frame: safe stop
  EXPECT_EQ(actuator.last().norm(), 0.0f);
  EXPECT_EQ(test::allocation_count() - before, 0u);
}

#include "mppi_vs/firmware/mppi/controller.hpp"
#include "mppi_vs/firmware/mppi/ibvs_model.hpp"
#include "mppi_vs/platform/host/thread_pool.hpp"

TEST(NoAllocation, MppiControlStepsSerialAndThreaded) {
  using Controller = mppi::MppiController<mppi::IbvsModel, 64, 20, 2>;
  static Controller c;  // static storage, as on the board
  mppi::IbvsModel m =
      mppi::make_ibvs_model(test::target_at(paper_desired_pose_1<double>()), CameraIntrinsics<float>::paper());
  ASSERT_EQ(c.configure(mppi::MppiParams{}, m, CameraIntrinsics<float>::paper()), Status::kOk);
  const auto f = test::frame_at(pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15));
  ASSERT_EQ(c.reset(f), Status::kOk);
  platform::ThreadPool pool(2);  // created at start-up
  Vec6<float> v;
#if defined(MPPI_VS_TEST_ASAN)
  // The sanitizer runtimes allocate lazily the first time a path runs (3
  // allocations in the first serial and pooled steps, none after): warm up.
  // Without sanitizers the count starts at the very first step.
  ASSERT_EQ(c.step(f, v), Status::kOk);
  ASSERT_EQ(c.step(f, v, pool), Status::kOk);
#endif
  const std::size_t before = test::allocation_count();
  for (int k = 0; k < 20; ++k) {
    ASSERT_EQ(c.step(f, v), Status::kOk);
    ASSERT_EQ(c.step(f, v, pool), Status::kOk);
    c.observe_applied_twist(v);
  }
  EXPECT_EQ(test::allocation_count() - before, 0u);
}

// The board's loop with the joint-limit term: the encoder port, the
// joint-rate map (eJe and its pseudo-inverse) and the step allocate nothing.
TEST(NoAllocation, MppiLoopTickWithTheJointTermAndEncoder) {
  using Controller = mppi::MppiController<mppi::IbvsModel, 64, 20, 1>;
  static Controller c;
  mppi::IbvsModel m =
      mppi::make_ibvs_model(test::target_at(paper_desired_pose_1<double>()), CameraIntrinsics<float>::paper());
  m.joints.enabled = true;
  const auto limits = afma6::JointLimits<double>::legacy();
  m.joints.set_bounds(limits, 0.02);
  ASSERT_EQ(c.configure(mppi::MppiParams{}, m, CameraIntrinsics<float>::paper()), Status::kOk);
  FakeClock clock;
  platform::MailboxFeatureSensor<float> sensor;
  platform::LatchVelocityActuator<float> actuator;
  platform::MailboxJointEncoder encoder;
  ControlLoop<float, Controller, FakeClock, platform::MailboxFeatureSensor<float>,
              platform::LatchVelocityActuator<float>, platform::MailboxJointEncoder>
      loop(c, clock, sensor, actuator, encoder);
  const auto f = test::frame_at(pose_from_paper(0.44, -0.23, -1.35, 10.95, -20.48, -50.15));
  const afma6::Joints<double> q = 0.5 * (limits.q_min + limits.q_max);
  const auto tick = [&](int k) {
    FeatureFrame<float> fk = f;
    fk.sequence = static_cast<std::uint32_t>(k);
    fk.stamp_ns = clock.t;
    sensor.post(fk);
    encoder.post(q);
    return loop.tick().status;
  };
#if defined(MPPI_VS_TEST_ASAN)
  ASSERT_EQ(tick(0), Status::kOk);  // the sanitizer runtimes' lazy first-use allocations (see above)
#endif
  const std::size_t before = test::allocation_count();
  for (int k = 1; k <= 10; ++k) ASSERT_EQ(tick(k), Status::kOk);
  EXPECT_GT(actuator.last().norm(), 0.0f);
  EXPECT_EQ(test::allocation_count() - before, 0u);
}

// The controller's storage grows with K and with T but has no K x T term:
// the noise is regenerated from its streams instead of stored (8.4 MB at
// 2000 x 175 as a float tensor). A K x T member would make the mixed
// difference below c K T for some c > 0; the block padding of K (16 lanes)
// is linear in the rounded K, so K multiples of 16 keep it exact.
template <int K, int T>
constexpr std::size_t controller_bytes() {
  return sizeof(mppi::MppiController<mppi::IbvsModel, K, T, 1>);
}
TEST(Footprint, ControllerStorageHasNoSamplesTimesHorizonTerm) {
  constexpr std::size_t big = controller_bytes<2000, 175>() + controller_bytes<64, 56>();
  constexpr std::size_t mixed = controller_bytes<2000, 56>() + controller_bytes<64, 175>();
  EXPECT_EQ(big, mixed);
  constexpr std::size_t big2 = controller_bytes<4000, 250>() + controller_bytes<112, 50>();
  constexpr std::size_t mixed2 = controller_bytes<4000, 50>() + controller_bytes<112, 250>();
  EXPECT_EQ(big2, mixed2);
  // And it is small beside the tensor it avoids (K T 6 floats).
  constexpr std::size_t paper_size = controller_bytes<2000, 175>();
  EXPECT_LT(paper_size, std::size_t{2000} * 175 * 6 * sizeof(float) / 50);
}
