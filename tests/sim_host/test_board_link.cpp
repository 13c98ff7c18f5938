// BoardLink's lockstep protocol and its failures, against a fake board
// (fake_board.cpp, found on PATH as qemu-system-arm): a board that dies, one
// that sends what is not its frames, a bad CRC, a report without its
// command; and under line faults, the statuses a board that always says ok
// cannot explain.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "mppi_vs/sim/board_link.hpp"

using namespace mppi_vs;
using namespace mppi_vs::sim;

namespace {
// Puts the fake board first on PATH and picks its behaviour.
struct FakeBoard {
  explicit FakeBoard(const char* mode) {
    const char* path = std::getenv("PATH");
    old_path_ = path ? path : "";
    ::setenv("PATH", (std::string(MPPI_VS_FAKE_BOARD_DIR) + ":" + old_path_).c_str(), 1);
    ::setenv("FAKE_BOARD", mode, 1);
  }
  ~FakeBoard() { ::setenv("PATH", old_path_.c_str(), 1); }
  std::string old_path_;
};

// The image only has to be readable: the fake does not load it.
const char* kImage = MPPI_VS_FAKE_BOARD_DIR "/qemu-system-arm";

FeatureFrame<float> frame(std::uint32_t k) {
  FeatureFrame<float> f;
  f.sequence = k;
  for (int i = 0; i < kNumPoints; ++i) {
    f.uv[i] = Vec2<float>(100.0f + 50.0f * static_cast<float>(i), 200.0f);
    f.cP[i] = Vec3<float>(0.0f, 0.0f, 0.7f);
  }
  return f;
}

std::unique_ptr<BoardLink> started(std::string& err) {
  auto b = BoardLink::start(kImage, &err);
  if (b && !b->send_target(VisualTarget<float>{}, 1, &err)) b.reset();
  return b;
}
}  // namespace

TEST(BoardLink, AGoodBoardsPeriodsComeBackInOrder) {
  FakeBoard fake("good");
  std::string err;
  auto b = started(err);
  ASSERT_TRUE(b) << err;
  for (std::uint32_t k = 0; k < 5; ++k) {
    const FeatureFrame<float> f = frame(k);
    const auto t = b->period(&f, Vec6<double>::Zero(), Vec6<float>::Zero(), &err);
    ASSERT_TRUE(t) << k << ": " << err;
    EXPECT_EQ(t->status, Status::kOk);
    EXPECT_EQ(t->compute_ns, 1000u);
  }
}

// The board's frames are taken by their boundaries: a request's start
// inside a command's payload is no frame (an earlier host side refused it as
// a bad CRC, in one campaign episode in 120).
TEST(BoardLink, AFrameStartInsideAPayloadIsNoFrame) {
  FakeBoard fake("sync_in_payload");
  std::string err;
  auto b = started(err);
  ASSERT_TRUE(b) << err;
  for (std::uint32_t k = 0; k < 3; ++k) {
    const FeatureFrame<float> f = frame(k);
    const auto t = b->period(&f, Vec6<double>::Zero(), Vec6<float>::Zero(), &err);
    ASSERT_TRUE(t) << k << ": " << err;
    std::uint32_t bits = 0;
    std::memcpy(&bits, &t->command(0), sizeof bits);
    EXPECT_EQ(bits, 0x3F015AA5u);
  }
}

TEST(BoardLink, ADeadImageIsAnErrorWithItsExitStatus) {
  FakeBoard fake("die");
  std::string err;
  EXPECT_FALSE(BoardLink::start(kImage, &err));
  EXPECT_NE(err.find("exited with status 3"), std::string::npos) << err;
}

TEST(BoardLink, ProtocolBreachesAreErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"garbage", "not one of its frames"},
      {"bad_crc", "failed its CRC"},
      {"no_command", "reported on a command it did not send"},
  };
  for (const auto& [mode, why] : cases) {
    FakeBoard fake(mode);
    std::string err;
    auto b = started(err);
    ASSERT_TRUE(b) << mode << ": " << err;
    const FeatureFrame<float> f = frame(0);
    EXPECT_FALSE(b->period(&f, Vec6<double>::Zero(), Vec6<float>::Zero(), &err)) << mode;
    EXPECT_NE(err.find(why), std::string::npos) << mode << ": " << err;
  }
}

// Without a frame the board must say no_frame; the fake always says ok: on a
// sound line that is an error naming the period, on a faulty one a count.
TEST(BoardLink, AStatusTheLineDoesNotExplainIsCaught) {
  {
    FakeBoard fake("good");
    std::string err;
    auto b = started(err);
    ASSERT_TRUE(b) << err;
    EXPECT_FALSE(b->period(nullptr, Vec6<double>::Zero(), Vec6<float>::Zero(), &err));
    EXPECT_NE(err.find("period 0: the board gave ok"), std::string::npos) << err;
  }
  FakeBoard fake("good");
  std::string err;
  auto b = started(err);
  ASSERT_TRUE(b) << err;
  b->set_line_faults(0.3, 7);
  // The fake is right about its answers (no_joint_reading exactly when it
  // got none) and never says no_frame, which a board must when its frame
  // was lost: those periods, and only those, are mismatches.
  int joint_timeouts = 0;
  for (std::uint32_t k = 0; k < 30; ++k) {
    const LinkFaultCounts before = b->link_faults();
    const FeatureFrame<float> f = frame(k);
    const auto t = b->period(&f, Vec6<double>::Zero(), Vec6<float>::Zero(), &err);
    ASSERT_TRUE(t) << k << ": " << err;
    const LinkFaultCounts& c = b->link_faults();
    const bool frame_lost = c.features_lost > before.features_lost;
    joint_timeouts += t->status == Status::kNoJointReading;
    EXPECT_EQ(c.status_mismatches - before.status_mismatches, frame_lost ? 1 : 0) << k;
  }
  const LinkFaultCounts& c = b->link_faults();
  EXPECT_GT(c.features_lost, 0);
  EXPECT_GT(joint_timeouts, 0);
  EXPECT_EQ(c.status_mismatches, c.features_lost);
}
